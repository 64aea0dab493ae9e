"""scripts/junit.py, the counting of scripts/test: every case once, a rostest by its node's
report (its own file passes whenever the node wrote one), the reliability cases (bad inputs,
faults, malformed files) found by name."""
import importlib.util
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[3]
spec = importlib.util.spec_from_file_location("junit", ROOT / "scripts" / "junit.py")
junit = importlib.util.module_from_spec(spec)
spec.loader.exec_module(junit)


def write(directory, name, cases):
    body = "".join('<testcase classname="%s" name="%s">%s</testcase>' % (c, n, extra) for c, n, extra in cases)
    (directory / name).write_text('<testsuite tests="%d">%s</testsuite>' % (len(cases), body))


def test_words_match_snake_and_camel_case_names_but_not_inside_words():
    assert junit.holds_words("rosunit-bad_input BadInput test_empty_cloud", ("bad", "input"))
    assert junit.holds_words("ConversionsFuzz RandomMessages", ("fuzz",))
    assert junit.holds_words("test_fault_master_restart", ("fault",))
    assert not junit.holds_words("PipelineParamsTest ShippedDefaultsLoad", ("fault",))


def test_summary_counts_rostest_by_its_node_report_and_reliability_cases_by_name(tmp_path, capsys):
    write(tmp_path, "rostest-test_bad_input.xml", [("rostest.runner.RosTest", "testbad_input", "")])
    write(tmp_path, "rosunit-bad_input.xml", [("BadInput", "test_empty_cloud", ""),
                                              ("BadInput", "test_nan", "<failure message='no status'/>")])
    write(tmp_path, "rostest-test_crashed.xml", [("rostest.runner.RosTest", "testcrashed", "<failure message='no results'/>")])
    write(tmp_path, "rosunit-fault_manager_respawn.xml", [("ManagerRespawn", "test_objects_again", "")])
    write(tmp_path, "pytest.xml", [("test_cli", "test_malformed_csv", ""), ("test_cli", "test_defaults", ""),
                                   ("test_cli", "test_skipped", "<skipped/>")])
    write(tmp_path, "gtest-x.xml", [("ConversionsFuzz", "Random", "<failure message='boom'/>")])
    assert junit.summary(tmp_path) == 1
    lines = capsys.readouterr().out.splitlines()
    assert lines[-2] == "reliability: 3 bad inputs, 1 faults, 1 malformed files tried"
    assert lines[-1] == "tests: 4 passed, 3 failed, 1 skipped"
