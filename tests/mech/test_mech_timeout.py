"""``analyze(system, timeout=T)`` stops inside the step that runs at the limit (issue 15).

The deadline is made to pass at the start of a step after the decomposition (the progress
callback, called there, waits until the limit is past): the step's own loop must then
raise at its first unit of work, naming it, instead of finishing the stage (before, only
the end of each stage was checked: ``analyze > transitions``).  A bound, not a benchmark:
the error must come within 3 s of the limit.
"""

import time

import pytest
import trigfactor

from mechanisms.analysis import analyze
from mechanisms.linkages.eight_link import EightLink

#: Seconds of the limit: the 8-link reaches its transitions in well under a second here,
#: so a loaded machine has room before the step the test waits in.
LIMIT = 3.0


@pytest.mark.parametrize("message, step", [
    ("looking for real admissible points", "real points of component 1 of 6"),
    ("computing characteristics", "characteristics of mode 1 of 5"),
    # the transitions start with the symmetries' mode permutations (checked per mode)
    ("intersecting pairs of modes", "transitions: symmetries"),
])
def test_timeout_names_the_step_inside_the_stage(message, step):
    system = EightLink().build()
    start = time.monotonic()

    def progress(msg):
        if message in msg:            # the limit passes while the step starts
            time.sleep(max(0.0, start + LIMIT - time.monotonic()) + 0.05)

    with pytest.raises(trigfactor.TimeoutExceeded) as info:
        analyze(system, timeout=LIMIT, progress=progress)
    elapsed = time.monotonic() - start
    exc = info.value
    assert exc.steps[:2] == ["analyze", step], exc.steps
    assert exc.limit == LIMIT and f"time limit of {LIMIT:g} s exceeded in analyze > {step}" in str(exc)
    assert elapsed < LIMIT + 3.0



def test_isolated_analysis_gives_the_in_process_report():
    # analyze(timeout=) runs in an isolated process (trigfactor.isolation); the paper's
    # 8-link result must come back the same as in the process, timings aside
    import json

    def strip(report):
        data = json.loads(report.to_json())
        data.pop("timings", None)
        return data
    system = EightLink().build()
    messages = []
    there = analyze(system, timeout=300, progress=messages.append)
    with trigfactor.in_process():
        here = analyze(system, timeout=300)
    assert strip(there) == strip(here)
    assert [m.dof for m in there.modes] == [2, 1, 1, 1, 1] and len(there.transitions) == 8
    assert any("motion modes" in m for m in messages)
