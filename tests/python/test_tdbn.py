"""The Python module against the `tdbn` tool: the same numbers, the same models, the same
messages."""
import json

import numpy as np
import pytest

import tdbn
from conftest import FIXTURES, MODELS, cli_error, read_csv


@pytest.mark.parametrize("model, script, extra", [
    ("original", "walk@0,run@100,walk:0.5+run:0.5@200", {}),
    ("original_root_motion", "walk@0,run@60", {"headings": "0@0,90@80"}),
    ("rs", "run@0,walk@50", {"travel": "none", "foot_ik": False}),
])
def test_generate_equals_the_cli_csv(cli, tmp_path, model, script, extra):
    path = MODELS / f"{model}.tdbn"
    args = ["generate", "--model", path, "--commands", script, "--steps", 240,
            "--csv", tmp_path / "g.csv"]
    if "headings" in extra:
        args += ["--heading", extra["headings"]]
    if extra.get("travel"):
        args += ["--travel", extra["travel"]]
    if extra.get("foot_ik") is False:
        args += ["--no-ik"]
    done = cli(*args)
    assert done.returncode == 0, done.stderr
    header, rows = read_csv(tmp_path / "g.csv")
    m = tdbn.load(str(path))
    values, channels = m.generate(commands=script, steps=240, **extra)
    first = 2 + len(m.gaits)  # step, time_s, command.<gait>...
    assert header[first:] == channels
    assert values.shape == (240, len(channels))
    # To the last printed digit: the CSV prints the shortest text that reads back as the value.
    expected = np.array([[float(v) for v in r[first:]] for r in rows])
    assert np.array_equal(values, expected)


def test_generator_stepped_by_hand_equals_generate():
    m = tdbn.load(str(MODELS / "original.tdbn"))
    values, _ = m.generate(commands="walk@0,run@40", steps=80, headings="0@0,45@60")
    g = m.generator()
    walk, run = g.command("walk"), g.command("run")
    frames = [g.step(walk if s < 40 else run, heading=45.0 if s >= 60 else None)
              for s in range(80)]
    assert g.steps == 80
    assert np.array_equal(np.array(frames), values)
    # Command texts step the same; reset starts over.
    g.reset()
    again = [g.step("walk" if s < 40 else "run", 45.0 if s >= 60 else None) for s in range(80)]
    assert np.array_equal(np.array(again), values)


def test_analysis_posteriors_equal_the_cli_csv(cli, tmp_path):
    # A clip the model made itself (AMC on the model's skeleton), analysed both ways.
    model = MODELS / "original.tdbn"
    done = cli("generate", "--model", model, "--commands", "walk@0,run@120", "--steps", 240,
               "--amc", tmp_path / "clip.amc")
    assert done.returncode == 0, done.stderr
    done = cli("analyze", "--model", model, "--amc", tmp_path / "clip.amc", "--fps", 40,
               "--csv", tmp_path / "a.csv")
    assert done.returncode == 0, done.stderr
    header, rows = read_csv(tmp_path / "a.csv")
    m = tdbn.load(str(model))
    r = tdbn.analyze(m, str(tmp_path / "clip.amc"), fps=40)
    assert r["gaits"] == ["walk", "run"]
    posterior = r["posterior"]
    assert posterior.shape == (len(rows), 2)
    assert header[2:4] == ["posterior.walk", "posterior.run"]
    compared = 0
    for s, row in enumerate(rows):
        if row[4] == "":  # before the model's history: no posterior printed
            assert r["gait"][s] == -1
            continue
        for k in range(2):
            assert "%.6g" % posterior[s, k] == row[2 + k], (s, k)
        assert m.gaits[r["gait"][s]] == row[4]
        compared += 1
    assert compared > 200
    # The clip walks, then runs: the recognised gait says so.
    assert r["gait"][60] == 0 and r["gait"][200] == 1


def test_training_gives_the_cli_model_byte_for_byte(cli, cmu, tmp_path):
    config = tmp_path / "short.json"
    config.write_text(json.dumps({"layer1": {"epochs": 2}, "layer2": {"epochs": 2}}))
    data = cmu / "35"
    done = cli("train", "--config", config, "--data", data, "--gait", "walk=35_01.amc",
               "--gait", "run=35_17.amc", "--variant", "rs", "--seed", 7, "--threads", 2,
               "--out", tmp_path / "cli.tdbn", "--quiet")
    assert done.returncode == 0, done.stderr
    m = tdbn.train(data=str(data), gaits={"walk": ["35_01.amc"], "run": ["35_17.amc"]},
                   variant="rs", seed=7, threads=2, config=str(config))
    assert (m.variant, m.seed, m.gaits) == ("rs", 7, ["walk", "run"])
    m.save(str(tmp_path / "py.tdbn"))
    assert (tmp_path / "py.tdbn").read_bytes() == (tmp_path / "cli.tdbn").read_bytes()
    # Another seed gives another model (the comparison can fail).
    tdbn.train(data=str(data), gaits={"walk": ["35_01.amc"], "run": ["35_17.amc"]},
               variant="rs", seed=8, threads=2, config=str(config)).save(str(tmp_path / "8.tdbn"))
    assert (tmp_path / "8.tdbn").read_bytes() != (tmp_path / "cli.tdbn").read_bytes()
    with pytest.raises(tdbn.Error, match="exists"):
        m.save(str(tmp_path / "py.tdbn"))


def test_training_by_labels_styles_and_rig_gives_the_cli_model(cli, bandai, tmp_path):
    config = tmp_path / "short.json"
    config.write_text(json.dumps({"layer1": {"epochs": 2}, "layer2": {"epochs": 2}}))
    data = bandai / "dataset-2"
    labels = "dataset-2_{gait}_{style}_00[12].bvh"
    done = cli("train", "--config", config, "--data", data, "--labels", labels, "--gait", "walk",
               "--gait", "run", "--style", "normal", "--style", "exhausted",
               "--rig", "left_ankle=Foot_L", "--out", tmp_path / "cli.tdbn", "--quiet")
    assert done.returncode == 0, done.stderr
    m = tdbn.train(data=str(data), gaits={"walk": [], "run": []}, config=str(config),
                   labels=labels, styles=["normal", "exhausted"], rig={"left_ankle": "Foot_L"})
    assert (m.gaits, m.styles, m.learned_turn) == (["walk", "run"], ["normal", "exhausted"], False)
    m.save(str(tmp_path / "py.tdbn"))
    assert (tmp_path / "py.tdbn").read_bytes() == (tmp_path / "cli.tdbn").read_bytes()
    with pytest.raises(tdbn.Error, match="Foot_X"):
        tdbn.train(data=str(data), gaits={"walk": [], "run": []}, config=str(config),
                   labels=labels, rig={"left_ankle": "Foot_X"})
    assert tdbn.load(str(MODELS / "bandai_styles.tdbn")).learned_turn


def test_bad_input_raises_the_tools_message(cli, tmp_path):
    bad = tmp_path / "bad.tdbn"
    bad.write_bytes(b"not a model at all\n")
    message = cli_error(cli("generate", "--model", bad, "--csv", tmp_path / "x.csv"))
    with pytest.raises(tdbn.Error) as raised:
        tdbn.load(str(bad))
    assert str(raised.value) == message
    assert str(bad) in message
    # A bad script: the same message as `tdbn generate --commands`.
    model = MODELS / "original.tdbn"
    message = cli_error(cli("generate", "--model", model, "--commands", "fly@0",
                            "--csv", tmp_path / "x.csv"))
    with pytest.raises(tdbn.Error) as raised:
        tdbn.load(str(model)).generate(commands="fly@0")
    assert str(raised.value) == message
    assert isinstance(raised.value, ValueError)
    with pytest.raises(tdbn.Error, match="unknown gait 'fly'"):
        tdbn.load(str(model)).generator().step("fly")
    with pytest.raises(tdbn.Error, match="cannot open|No such file"):
        tdbn.read_bvh(str(tmp_path / "missing.bvh"))


def test_bvh_and_amc_read_into_arrays():
    bvh = tdbn.read_bvh(str(FIXTURES / "tiny.bvh"))
    assert bvh.values.shape == (2, 9)
    assert bvh.channels == ["hips.TX", "hips.TY", "hips.TZ", "hips.RZ", "hips.RX", "hips.RY",
                            "knee.RZ", "knee.RX", "knee.RY"]
    assert bvh.fps == pytest.approx(30, rel=1e-4)
    assert bvh.values[1, 3] == 90.0 and bvh.values[0, 1] == 100.0
    amc = tdbn.read_amc(str(FIXTURES / "tiny.amc"), str(FIXTURES / "tiny.asf"), fps=120)
    assert amc.values.shape[0] == 3 and amc.fps == 120
    assert len(amc.channels) == amc.values.shape[1]
    root = [amc.channels.index(f"root.T{a}") for a in "XYZ"]
    assert list(amc.values[0, root]) == [1.0, 2.0, 3.0]
    assert list(amc.values[2, root]) == [0.0, 0.0, 0.0]
