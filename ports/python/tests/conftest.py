"""Prints the Hypothesis seed and an `N passed, M failed` line for the vectors and the properties."""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import settings

# No example database on disk (a fresh clone behaves like any other run); on a failure Hypothesis
# prints the blob that replays it, and test.sh prints the seed it passed.
settings.register_profile("rayhit", database=None, print_blob=True)
settings.load_profile("rayhit")

_counts: dict[str, Counter[str]] = {"vectors": Counter(), "properties": Counter(), "batch": Counter()}


def pytest_report_header(config: pytest.Config) -> str:
    seed = config.getoption("hypothesis_seed", default=None)
    return f"hypothesis seed: {seed if seed is not None else 'random (pass --hypothesis-seed=N to fix it)'}"


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    group = "vectors" if "test_vectors.py::test_vector[" in report.nodeid else None
    if "test_properties.py::" in report.nodeid:
        group = "properties"
    if "test_batch.py::" in report.nodeid:
        group = "batch"
    if group is None:
        return
    if report.when == "call" or (report.when == "setup" and not report.passed):
        _counts[group]["passed" if report.passed else "failed"] += 1


def pytest_terminal_summary(terminalreporter: pytest.TerminalReporter) -> None:
    for group, c in _counts.items():
        terminalreporter.write_line(f"{group}: {c['passed']} passed, {c['failed']} failed")
