"""simspace.montecarlo: a campaign flown from Python gives the statistics `simspace
montecarlo` writes, the same on one and two threads, and its samples as arrays."""

import json

import simspace
from conftest import SOURCE_DIR

CAMPAIGN = SOURCE_DIR / "tests" / "fixtures" / "montecarlo" / "fast_campaign.yaml"


def test_statistics_do_not_depend_on_the_thread_count(tmp_path):
    one = simspace.montecarlo(CAMPAIGN, tmp_path / "one", samples=12, seed=5, threads=1)
    two = simspace.montecarlo(CAMPAIGN, tmp_path / "two", samples=12, seed=5, threads=2)
    assert one.flown == 12 and two.flown == 12
    assert one.statistics == two.statistics
    written = json.loads((tmp_path / "one" / "statistics.json").read_text())
    assert written == one.statistics
    samples = one.samples()
    assert sorted(samples["sample"].tolist()) == list(range(12))


def test_a_bad_campaign_is_an_input_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(CAMPAIGN.read_text().replace("samples:", "samples: 0 #"))
    try:
        simspace.montecarlo(bad, tmp_path / "out")
    except simspace.InputError as e:
        assert e.file.endswith("bad.yaml")
    else:
        raise AssertionError("expected an InputError")
