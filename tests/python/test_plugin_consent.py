"""Consent for code from Python (docs/trust.md): a scenario's `plugins:` is
opened only with allow_plugins=True or when the caller loads the library
itself (plugins=[...]). The fixture plugin's constructor appends to the file
HBIRD_TEST_PLUGIN_MARKER names, so a test sees whether it was opened."""

import os
import shutil

import pytest

import hbird

SOURCE = os.environ["HBIRD_SOURCE_DIR"]
MARKER_PLUGIN = os.environ["HBIRD_TEST_MARKER_PLUGIN"]


def write_scenario(tmp_path):
    (tmp_path / "lib").mkdir()
    shutil.copy(MARKER_PLUGIN, tmp_path / "lib" / "marker.so")
    path = tmp_path / "named.yaml"
    path.write_text(
        "plant: {model_file: '%s/models/hummingbird_stand.xml'}\n"
        "trials: 2\ntiming: {trial_length_s: 1}\n"
        "law: {name: test-marker}\nplugins: [lib/marker.so]\n" % SOURCE)
    return str(path), str(tmp_path / "lib" / "marker.so")


@pytest.fixture
def marker(tmp_path, monkeypatch):
    path = tmp_path / "constructor.marker"
    monkeypatch.setenv("HBIRD_TEST_PLUGIN_MARKER", str(path))
    return path


def test_load_scenario_refuses_a_named_plugin_before_opening_it(
        tmp_path, marker):
    scenario, library = write_scenario(tmp_path)
    with pytest.raises(hbird.InputError) as raised:
        hbird.load_scenario(scenario)
    message = str(raised.value)
    assert message.startswith(scenario + ":5:11: plugins[0]: " + library)
    assert "pass allow_plugins=True" in message
    assert not marker.exists()
    with pytest.raises(hbird.InputError):
        hbird.parse_scenario(open(scenario).read(), scenario)
    assert not marker.exists()


def test_allow_plugins_or_the_callers_own_plugin_opens_it(tmp_path, marker):
    scenario, library = write_scenario(tmp_path)
    loaded = hbird.load_scenario(scenario, allow_plugins=True)
    assert loaded.plugins == [library]
    assert marker.exists()
    marker.unlink()
    # Already open in this process: the constructor does not run again, but
    # the scenario reads with the caller's own plugins= as consent.
    again = hbird.load_scenario(scenario, plugins=[library])
    assert again.plugins == [library]
