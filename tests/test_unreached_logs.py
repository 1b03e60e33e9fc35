"""A workflow step's log (``infra.logs.log_to``): its messages, warnings and uncaught errors go
to the step's log file, each line stamped with the time and the level."""

from __future__ import annotations

import logging
import re
import sys
import warnings

import pytest

from forcechains.infra.logs import log_to

#: "2025-01-31 12:00:00,123 INFO message": the time, the level, the message.
STAMP = r"\d{4}-\d\d-\d\d \d\d:\d\d:\d\d,\d{3}"


@pytest.fixture
def restored(monkeypatch):
    """The test process's logging, warnings and excepthook as they were, after the test."""
    root = logging.getLogger()
    handlers, level = root.handlers[:], root.level
    monkeypatch.setattr(sys, "excepthook", sys.excepthook)
    with warnings.catch_warnings():
        warnings.simplefilter("always")
        yield
        logging.captureWarnings(False)
    for h in root.handlers[:]:
        if h not in handlers:
            root.removeHandler(h)
            h.close()
    root.handlers[:] = handlers
    root.setLevel(level)


def lines(path) -> list[str]:
    return path.read_text().splitlines()


def test_messages_at_info_and_above_go_to_the_log_with_time_and_level(tmp_path, restored):
    """The folders of the log are made; the logger is "forcechains".
    INFO and WARNING are written as "time LEVEL message"; DEBUG is not."""
    path = tmp_path / "logs" / "case" / "analyse.log"
    log = log_to(path)
    assert log is logging.getLogger("forcechains")
    log.debug("not this")
    log.info("read %d grains", 36)
    log.warning("slow")
    assert len(lines(path)) == 2
    assert re.fullmatch(f"{STAMP} INFO read 36 grains", lines(path)[0]), lines(path)
    assert re.fullmatch(f"{STAMP} WARNING slow", lines(path)[1]), lines(path)


def test_a_second_log_replaces_the_first(tmp_path, restored):
    """A step that calls log_to again logs to the new file only (in a folder that exists)."""
    first, second = tmp_path / "a.log", tmp_path / "b.log"
    log_to(first).info("one")
    log_to(second).info("two")
    assert [ln.split(" ", 2)[2] for ln in lines(first)] == ["INFO one"]
    assert [ln.split(" ", 2)[2] for ln in lines(second)] == ["INFO two"]


def test_python_warnings_go_to_the_log(tmp_path, restored):
    """A Python warning is logged as a WARNING: where it was raised, its category and its text."""
    path = tmp_path / "step.log"
    log_to(path)
    warnings.warn("mean of empty slice", RuntimeWarning, stacklevel=1)
    (first, *_) = lines(path)
    assert re.fullmatch(f"{STAMP} WARNING .*: RuntimeWarning: mean of empty slice", first), first


def test_an_uncaught_error_is_logged_with_its_traceback_and_still_reported(tmp_path, restored, capsys):
    """The excepthook logs "failed: Kind: message" and the traceback as an ERROR.
    Then Python's own hook prints it to stderr as before."""
    path = tmp_path / "step.log"
    log_to(path)
    try:
        raise ValueError("no pairs in pairs.dump")
    except ValueError as err:
        sys.excepthook(type(err), err, err.__traceback__)
    text = lines(path)
    assert re.fullmatch(f"{STAMP} ERROR failed: ValueError: no pairs in pairs.dump", text[0]), text
    assert text[1] == "Traceback (most recent call last):"
    assert text[-1] == "ValueError: no pairs in pairs.dump"
    err = capsys.readouterr().err.splitlines()
    assert err[0] == "Traceback (most recent call last):" and err[-1] == "ValueError: no pairs in pairs.dump"
