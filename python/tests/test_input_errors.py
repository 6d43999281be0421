"""Bad input raises lampyris.InputError carrying the command line's one-line message.

Each broken scene is loaded through the API and run by `lampyris run`: the exception's text is
what the CLI prints after "lampyris: " (it exits 2), and it names the file and the line.
"""
import pytest

import lampyris
from conftest import cup_lamp, write_scene

GOOD = cup_lamp()

# (what is broken, the scene text, the line the message must name)
CASES = [
    ("reflectance above 1", GOOD.replace("reflectance: 0.88", "reflectance: 1.5"), 8),
    ("an unknown key", GOOD.replace("  black: {type: absorber}", "  black: {type: absorber, colour: black}"), 9),
    ("a missing STEP file", GOOD.replace("geometry:\n", "geometry:\n  - {step: missing.step, assign: [{default: black}]}\n"), 4),
    ("a negative flux", GOOD.replace("flux_lm: 30.0", "flux_lm: -2"), 12),
    ("malformed YAML", GOOD.replace("materials:\n", "materials:\n  al: [unclosed\n"), 9),  # where the parser notices
]


@pytest.mark.parametrize("what,text,line", CASES, ids=[c[0] for c in CASES])
def test_message_is_the_clis(tmp_path, cli, what, text, line):
    path = write_scene(tmp_path, text)
    with pytest.raises(lampyris.InputError) as raised:
        lampyris.Scene.load(str(path))
    message = str(raised.value)
    assert message.startswith(f"{path}:{line}:"), message
    assert (raised.value.file, raised.value.line) == (str(path), line)
    assert "\n" not in message
    done = cli("run", path, "--out", tmp_path / "out")
    assert done.returncode == 2
    assert done.stderr == f"lampyris: {message}\n"
    assert isinstance(raised.value, ValueError)


def test_missing_scene_file(tmp_path):
    with pytest.raises(lampyris.InputError, match="missing.yaml"):
        lampyris.Scene.load(str(tmp_path / "missing.yaml"))


def test_bad_run_options_and_edits(tmp_path):
    scene = lampyris.Scene.load(str(write_scene(tmp_path, GOOD)))
    with pytest.raises(lampyris.InputError, match=r"run: found max_seconds -1\.0+, expected a positive time"):
        scene.run(max_seconds=-1)
    with pytest.raises(lampyris.InputError, match="expected a relative error in"):
        scene.run(target_noise=2)
    with pytest.raises(lampyris.InputError, match=r"source 'led': found flux_lm -1, expected a positive luminous flux"):
        scene.sources["led"].flux_lm = -1
    with pytest.raises(lampyris.InputError, match="found a zero axis"):
        scene.sources["led"].axis = (0, 0, 0)
    with pytest.raises(lampyris.InputError, match="min_passes = 1, expected at least 2"):
        scene.trace.min_passes = 1
    with pytest.raises(KeyError, match="found no 'led9', expected one of led"):
        scene.sources["led9"]
    with pytest.raises(lampyris.InputError, match="part 'Reflector': found dielectric material 'pmma' for a part that is not a closed"):
        scene.parts["Reflector"].material = "pmma"
    with pytest.raises(lampyris.InputError, match="found no `regulation:` block"):
        scene.run(stop_when_decided=True)
    assert scene.edits == []
