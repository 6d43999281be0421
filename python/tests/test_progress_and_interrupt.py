"""Long runs: the progress callback, Ctrl-C stopping after the current pass, the GIL released.

Ctrl-C is a real SIGINT sent to this process while it traces: Python's handler runs when the
run polls it between passes, and the run stops as the command line's does, raising
lampyris.Interrupted (a KeyboardInterrupt) whose .result holds the passes traced so far.
"""
import os
import signal
import threading
import time

import pytest

import lampyris
from conftest import cup_lamp, write_scene


@pytest.fixture()
def long_scene(tmp_path):
    """The cup lamp with passes enough to last far longer than the tests let it."""
    text = cup_lamp(photons=20_000, passes=4).replace("max_passes: 4", "max_passes: 100000")
    return lampyris.Scene.load(str(write_scene(tmp_path, text)))


def test_progress_is_called_after_every_pass(tmp_path):
    scene = lampyris.Scene.load(str(write_scene(tmp_path, cup_lamp(passes=5))))
    seen = []
    result = scene.run(progress=seen.append)
    assert [p.passes for p in seen] == [1, 2, 3, 4, 5] == list(range(1, result.passes + 1))
    assert {p.stage for p in seen} == {"far field"}
    assert [p.photons for p in seen] == [20_000 * k for k in range(1, 6)]
    assert seen[0].noise is None or seen[0].noise > seen[-1].noise  # one pass: unknown noise
    assert all(a.seconds <= b.seconds for a, b in zip(seen, seen[1:]))


def test_ctrl_c_stops_after_the_current_pass(long_scene, tmp_path):
    passes = []
    done_at_signal = []

    def ctrl_c():
        done_at_signal.append(len(passes))
        os.kill(os.getpid(), signal.SIGINT)

    def on_pass(p):
        passes.append(p.passes)
        if p.passes == 2:  # Ctrl-C a little later, while a pass traces
            threading.Timer(0.05, ctrl_c).start()

    with pytest.raises(lampyris.Interrupted) as raised:
        long_scene.run(progress=on_pass, max_seconds=300)
    result = raised.value.result
    assert isinstance(raised.value, KeyboardInterrupt)
    assert result.interrupted and result.stopped_by == "interrupted"
    assert result.interrupted_in == f"the far field after pass {result.passes}"
    # The pass under way when the signal came was finished (its callback may itself be where
    # Python raised the KeyboardInterrupt, and not see it through); no pass began after it.
    assert done_at_signal and done_at_signal[0] <= result.passes <= done_at_signal[0] + 1
    assert result.passes - 1 <= passes[-1] <= result.passes
    assert result.intensity.cd.max() > 0
    # What was traced can be saved, as the CLI writes it when interrupted; but not reported on.
    result.save(str(tmp_path / "partial"))
    assert sorted(p.name for p in (tmp_path / "partial").iterdir()) == ["intensity.csv", "intensity.ies", "intensity.ldt", "run.json"]
    with pytest.raises(lampyris.InputError, match="found an interrupted run"):
        result.save(str(tmp_path / "report"), report=True)
    # The scene is intact: it runs again.
    long_scene.trace.max_passes = 2
    assert long_scene.run().passes == 2


def test_an_exception_in_the_callback_stops_the_run_and_is_raised(long_scene):
    def failing(p):
        if p.passes == 2:
            raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        long_scene.run(progress=failing, max_seconds=300)
    long_scene.trace.max_passes = 2
    assert long_scene.run().passes == 2


def test_the_gil_is_released_while_tracing(tmp_path):
    """A Python thread keeps time stamps while the run traces. Holding the GIL through a pass,
    the run would let it in only inside the progress callbacks (and for at most one switch
    interval, 5 ms, after one began); so stamps well inside the gap between two callbacks show
    the GIL was released."""
    scene = lampyris.Scene.load(str(write_scene(tmp_path, cup_lamp(photons=150_000, passes=3))))
    stamps, calls = [], []
    done = threading.Event()

    def stamper():
        while not done.is_set():
            stamps.append(time.monotonic())
            time.sleep(0.001)

    def on_pass(p):
        calls.append(time.monotonic())

    thread = threading.Thread(target=stamper)
    thread.start()
    try:
        scene.run(progress=on_pass)
    finally:
        done.set()
        thread.join()
    assert len(calls) == 3
    margin = 0.02  # s: four switch intervals
    inside_gaps = [t for t in stamps if any(a + margin < t < b - margin for a, b in zip(calls, calls[1:]))]
    assert inside_gaps, f"no stamp between callbacks at {calls}"


def test_the_scene_cannot_be_edited_from_inside_its_run(long_scene):
    long_scene.trace.max_passes = 2

    def edit(p):
        long_scene.sources["led"].flux_lm = 1

    with pytest.raises(RuntimeError, match="the scene is being traced"):
        long_scene.run(progress=edit)
