"""The choice of short trig generators of an ideal, and its reuse between symmetric ideals.

:meth:`TrigIdeal.trig_generators <trigfactor.ideal.trig_ideal.TrigIdeal.trig_generators>`
keeps, from the sparsest candidate down, the generators that the ones kept before do
not already generate.  The components of a linkage's decomposition come in symmetric
families (a reflection ``s_a -> -s_a``, a permutation of angles of equal units): when
an ideal is the image of another under such a ring automorphism, its choice, its
reduced basis and its projections are the images of the other's, and are taken from it
(:meth:`GeneratorChoice.reflection_of`).  :class:`GeneratorChoice` holds these methods;
:class:`~trigfactor.ideal.trig_ideal.TrigIdeal` inherits them.
"""

from __future__ import annotations

import itertools

from trigfactor.core.element import TrigPoly
from trigfactor.core.multiple_angle import term_key, variable_context
from trigfactor.factoring.factorization import normalize
from trigfactor.groebner.bases import MonomialOrder, groebner
from trigfactor.groebner.ideal_ops import IntegerGrevlex
from trigfactor.groebner.reflections import reflect, reflection_between

__all__ = ["GeneratorChoice"]


class GeneratorChoice:
    """The trig-generator choice and symmetry reuse of :class:`~trigfactor.TrigIdeal`.

    A base class only: it works on the attributes a ``TrigIdeal`` sets up.
    """

    __slots__ = ()

    def _trig_generators(self):
        ring = self._ring
        if self.is_unit():
            return [ring.one()]
        cands = []
        seen = set()
        raw = set()
        basis = self._basis()
        # a component's generators are its basis elements themselves (the same objects):
        # they would give the same texts, dropped below, after a conversion each
        own = {id(p) for p in basis}
        for p in list(basis) + [g._poly for g in self._gens if id(g._poly) not in own]:
            t = ring.from_flint(p)
            # a component's generators are its basis in canonical form: normalising
            # (a Fourier conversion) once per distinct element gives the same list.
            # Distinct by flint's text of the canonical polynomial (one context: equal
            # texts, equal elements), not by the elements' hash (a text per coefficient)
            key = str(t._poly)
            if t.is_zero or key in raw:
                continue
            raw.add(key)
            # the components of one decomposition share this table (equal texts, equal
            # elements of the one ring): a basis element common to several is normalised once
            known = self._normal.get(key)
            if known is None:
                known = self._reflected_normal(t) if self._mirror is not None else None
                if known is None:
                    known = normalize(t)[1]
                self._normal[key] = known
            t = known
            key = str(t._poly)
            if key in seen:
                continue
            seen.add(key)
            degrees = t.degrees()
            cands.append((len(t.fourier()), sum(degrees), key, t, degrees))
        # sparsest first (the text, printed once above, breaks ties)
        cands.sort(key=lambda entry: entry[:3])
        degrees = [entry[4] for entry in cands]     # read once, for _mirrored_choice too
        cands = [entry[3] for entry in cands]
        chosen = self._mirrored_choice(cands, degrees)
        if chosen is not None:
            self._trig_work = (cands, chosen, degrees)
            return [cands[i] for i in chosen]
        # The tests run in FLINT's integer grevlex context (ring generator order, the
        # order of the basis): a candidate is kept when it does not reduce to zero
        # modulo the basis of the ones kept before, which grows by one polynomial at a
        # time.  The kept ones generate the ideal once their basis has its leading
        # monomials: they generate a subideal, and a subideal with the same leading
        # ideal is the ideal itself.  The bases grown are minimal, not reduced: the same
        # ideals and leading monomials, so the same answers, without the autoreduction.
        work = IntegerGrevlex(ring.generator_names)
        target = work.leading_monomials(work.integral(g) for g in self._basis())
        circles = self.circle_relations()
        current = [work.integral(c) for c in circles]    # a reduced basis already
        kept, chosen = [], []
        for i, t in enumerate(cands):
            w = work.integral(t._poly)
            if work.contains(current, w):
                continue
            kept.append(t)
            chosen.append(i)
            grown = work.extend(current, w, reduced=False)
            if grown is None:        # past FLINT's limits: the engine's Buchberger
                grown = [work.integral(g) for g in groebner(
                    [k._poly for k in kept] + circles, MonomialOrder.grevlex(list(ring.generator_names)))]
            current = grown
            # minimal bases: one element per leading monomial, so equal sets need equal sizes
            if len(current) == len(target) and work.leading_monomials(current) == target:
                break
        self._trig_work = (cands, tuple(chosen), degrees)
        return kept

    def _reflected_normal(self, t):
        """``normalize(t)[1]`` from the mirror's normalised element, or None.

        The mirror ``other = sigma(self)`` (``sigma`` negates some ``s_a`` and variables)
        normalised ``n = lam * sigma(t)`` already (looked up by text, up to sign):
        ``sigma`` maps ``cos(m.u)``, ``sin(m.u)`` to ``cos(m'.u)``, ``sin(m'.u)`` (``m'``
        with the reflected angles negated; made canonical, a sine changes sign) and the
        coefficients' variables to their images, so ``sigma(n)`` has the same integer
        coefficients up to sign, and is the normal form once its leading term is made
        positive: no Fourier conversion.  Checked to be a multiple of ``t`` (else None).
        """
        other, flips = self._mirror
        image = reflect(t._poly, flips)
        theirs = other._normal.get(str(image)) or other._normal.get(str(-image))
        if theirs is None or theirs._fourier is None:
            return None
        ring = self._ring
        names = ring.generator_names
        angles = {names.index(s): k for k, (_, s) in enumerate(ring.cs_pairs)}
        variables = {names.index(v): j for j, v in enumerate(ring.variables)}
        fa = {angles[i] for i in flips if i in angles}
        fv = [variables[i] for i in flips if i in variables]
        vctx = variable_context(ring)
        vgens = list(vctx.gens())
        for j in fv:
            vgens[j] = -vgens[j]
        out = {}
        for (m, which), coef in theirs._fourier.items():
            m2 = tuple(-x if k in fa else x for k, x in enumerate(m))
            negate = False
            if next((x for x in m2 if x), 0) < 0:
                m2 = tuple(-x for x in m2)
                negate = which == "sin"
            if fv:
                coef = coef.compose(*vgens, ctx=vctx)
            out[(m2, which)] = -coef if negate else coef
        keys = sorted(out, key=term_key, reverse=True)
        poly = reflect(theirs._poly, flips)
        if out[keys[0]].leading_coefficient() < 0:
            terms = {k: -out[k] for k in keys}
            poly = -poly
        else:
            terms = {k: out[k] for k in keys}
        if poly * t._poly.leading_coefficient() != t._poly * poly.leading_coefficient():
            return None
        return TrigPoly._new(ring, poly, terms)

    def _mirrored_choice(self, cands, degrees):
        """The indices the greedy choice keeps, taken from a related ideal's, or None.

        When each sorted candidate is ``cands[i] = lam_i sigma(theirs[i])`` (``lam_i`` a
        nonzero rational) for the sorted candidates of another ideal and a ring
        automorphism ``sigma`` that maps the circle relations onto themselves (negating
        some ``s_a``, permuting angles of equal units): the ideal of the first ``i``
        candidates and the circles is the image of the other's, so ``cands[i]`` lies in
        it exactly when ``theirs[i]`` lies in the other's.  The greedy choice keeps a
        candidate when it is not in that ideal (the ones it left out are in it already,
        so the ideal of the kept ones is the same), and stops only when every later one
        is in: the same indices.  The other is the mirror of :meth:`reflection_of`
        (``sigma`` its reflection), else one of the peers given there whose choice is
        made, with ``sigma`` found from the candidates.  None (and the greedy choice is
        made) when no such correspondence holds.  ``degrees`` are the candidates' trig
        degrees (``t.degrees()``, read once by the caller).
        """
        if self._mirror is not None:
            other, flips = self._mirror
            other.trig_generators()
            if other._trig_work is not None:
                theirs, chosen, _ = other._trig_work
                if len(theirs) == len(cands) and all(
                        _equal_up_to_sign(p._poly, reflect(q._poly, flips))
                        for p, q in zip(cands, theirs)):
                    return chosen
        ring = self._ring
        n = ring.nangles
        if not self._peers or n > 6:
            return None
        names = ring.generator_names
        pairs = [(names.index(c), names.index(s)) for c, s in ring.cs_pairs]
        s_indices = sorted(s for _, s in pairs)
        for peer in self._peers:
            if peer is self or peer._ring is not ring or peer._trig_work is None:
                continue
            theirs, chosen, their_degrees = peer._trig_work
            # the candidates up to the peer's last kept one must correspond; past it,
            # when the lists differ, sigma(peer) = self is checked (then every later
            # candidate is in the ideal of the kept ones, as in the peer)
            m = chosen[-1] + 1 if chosen else 0
            if not m or m > len(cands):
                continue
            whole = len(theirs) == len(cands)
            mine = [p._poly for p in cands[:m]]
            degs = degrees[:m]
            profile = [tuple(d[k] for d in degs) for k in range(n)]
            tdegs = their_degrees[:m]
            # sigma maps the degrees in angle k to those in angle perm[k]
            options = [[j for j in range(n) if ring.denominators[j] == ring.denominators[k]
                        and profile[j] == tuple(d[k] for d in tdegs)] for k in range(n)]
            for perm in itertools.product(*options):
                if len(set(perm)) != n:
                    continue
                image = list(range(len(names)))
                for k, j in enumerate(perm):
                    image[pairs[k][0]], image[pairs[k][1]] = pairs[j]
                first = _permuted(theirs[0]._poly, image)
                if first.monoms() != mine[0].monoms():      # the same terms, in order
                    continue
                moved = [first] + [_permuted(q._poly, image) for q in theirs[1:m]]
                flips = reflection_between(moved, mine, s_indices)
                if flips is None:
                    continue
                if whole and all(_equal_up_to_sign(p._poly, reflect(_permuted(q._poly, image), flips))
                                 for p, q in zip(cands[m:], theirs[m:])):
                    return chosen
                if self._is_image(peer, image, flips):
                    return chosen
        return None

    def _is_image(self, other, image, flips):
        """True when ``sigma(other) = self`` for ``sigma``: rename by ``image``, then negate
        ``flips`` (a ring automorphism): each basis, mapped, lies in the other ideal.

        The tests run on the integer forms of the bases (those of ``other`` were made
        for its own trig generators) with ``sigma`` and its inverse as substitutions.
        """
        work = IntegerGrevlex(self._ring.generator_names)
        gens = work.ctx.gens()
        flipped = set(flips)
        forward, back = [None] * len(image), [None] * len(image)
        for i, j in enumerate(image):
            sign = -1 if j in flipped else 1
            forward[i] = sign * gens[j]         # sigma(x_i) = +-x_j
            back[j] = sign * gens[i]            # so sigma^-1(x_j) = +-x_i
        mine = [work.integral(g) for g in self._basis()]
        theirs = [work.integral(g) for g in other._basis()]
        return (all(work.contains(mine, g.compose(*forward, ctx=work.ctx)) for g in theirs)
                and all(work.contains(theirs, g.compose(*back, ctx=work.ctx)) for g in mine))

    def reflection_of(self, others):
        """An ideal of ``others`` that this one is a reflection of: ``(other, angles)`` or None.

        The reflection in the angles ``F`` is the ring automorphism ``a -> -a`` for ``a``
        in ``F`` (``s_a -> -s_a``; circle relations map to themselves; ``F`` may also name
        variables ``v``, negated).  It keeps every
        monomial, so every monomial order: the reduced basis of the image of an ideal is
        the image of its reduced basis, each element made monic again.  So the ideal is
        ``sigma_F(other)`` exactly when its reduced grevlex basis is, element by element
        up to a scalar, the reflected basis of ``other``, which is what is checked.

        The first such pair is remembered (on this object only): :meth:`trig_generators`
        and :meth:`projection` then reuse ``other``'s work through ``sigma_F`` where it
        is already done (the same results, see :meth:`_mirrored_choice` and
        :meth:`projection`), and the projections they return know their own mirror.
        ``others`` are remembered too: :meth:`trig_generators` takes over the choice of
        one whose candidates are those of this ideal up to a signed permutation of the
        angles (checked there), reflection or not.

        Examples
        --------
        >>> from trigfactor import TrigRing
        >>> R = TrigRing(["x", "y"])
        >>> P = R.ideal(["cos(x) - cos(y)", "sin(x) - sin(y)"])
        >>> Q = R.ideal(["cos(x) - cos(y)", "sin(x) + sin(y)"])
        >>> Q.reflection_of([P])[1]
        ('x',)
        """
        ring = self._ring
        s_index = {ring.generator_names.index(s): a for a, (_, s) in zip(ring.angles, ring.cs_pairs)}
        # negating a variable keeps every monomial too (L -> -L)
        s_index.update({ring.generator_names.index(v): v for v in ring.variables})
        mine = self._basis()
        self._peers = tuple(others)
        for other in others:
            if other is self or not isinstance(other, GeneratorChoice) or other._ring is not ring:
                continue
            flips = reflection_between(other._basis(), mine, sorted(s_index))
            if flips is not None:
                self._mirror = (other, flips)
                return other, tuple(s_index[i] for i in flips)
        return None


def _equal_up_to_sign(p, q):
    """True when ``p == q`` or ``p == -q`` (the image is negated only when needed)."""
    return p == q or p == -q


def _permuted(poly, image):
    """``poly`` with generator ``i`` renamed to generator ``image[i]`` (same context)."""
    ctx = poly.context()
    gens = ctx.gens()
    return poly.compose(*[gens[j] for j in image], ctx=ctx)


def _monic_image(ring, g, flips):
    """The reflection of the basis element ``g`` (``flips``: generator indices), made monic.

    Monic for grevlex in the ring's generator order, as the engine's reduced bases are
    (an elimination basis restricted to the kept generators is grevlex on them: the
    same leading monomial).
    """
    image = reflect(g, flips)
    if image.is_zero():
        return image
    names = tuple(ring.generator_names)
    lead = max(g.monoms(), key=MonomialOrder.grevlex(list(names)).sort_key(names))
    return image / image.coefficient(image.monoms().index(lead))
