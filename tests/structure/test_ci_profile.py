"""The Hypothesis profiles of tests/conftest.py: CI runs derandomized, with a fixed number of
examples and no deadline, selected by CI=true (or HYPOTHESIS_PROFILE)."""

import os
import subprocess
import sys

from hypothesis import settings


def test_ci_profile_is_derandomized_with_fixed_examples_and_no_deadline():
    ci = settings.get_profile("ci")
    assert ci.derandomize and ci.database is None and ci.deadline is None
    assert ci.max_examples == 100


def test_ci_environment_selects_the_ci_profile():
    code = ("import sys; sys.path.insert(0, 'tests'); import conftest; "
            "from hypothesis import settings; print(settings.default.derandomize)")
    env = dict(os.environ, CI="true")
    env.pop("HYPOTHESIS_PROFILE", None)
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         cwd=os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
    assert out.stdout.strip() == "True", out.stderr[-500:]
