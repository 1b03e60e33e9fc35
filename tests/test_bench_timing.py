"""The suite's shared measurements (``forcechains.bench.timing``): /proc/stat's CPU counters,
the host's steal and other processes' load between two readings, settings timed in alternation,
medians, and the job counts of a real Snakemake dry run of the workflow."""

import os

import pytest

from forcechains.bench import timing

KINDS = timing.CPU_KINDS


def reading(**values):
    return {k: values.get(k, 0) for k in KINDS}


def test_cpu_jiffies_are_proc_stats_first_eight_counters_by_kind():
    """The first line of /proc/stat, "cpu" then user nice system idle iowait irq softirq steal:
    every kind counted, each at least the previous reading's (the counters only grow)."""
    first = timing.cpu_jiffies()
    fields = open("/proc/stat").read().splitlines()[0].split()
    assert fields[0] == "cpu" and list(first) == list(KINDS)
    second = timing.cpu_jiffies()
    assert all(second[k] >= first[k] >= 0 for k in KINDS)
    assert first["idle"] > 0


def test_steal_is_the_hosts_share_of_the_cpu_time_between_two_readings():
    before = reading(user=100, idle=100, steal=10)
    after = reading(user=160, idle=130, steal=20)  # 60 + 30 + 10 = 100 jiffies, 10 stolen
    assert timing.steal_fraction(before, after) == pytest.approx(0.1)
    assert timing.steal_fraction(before, before) == 0.0  # no time passed: no division by zero


def test_other_load_is_the_busy_time_not_spent_by_the_measured_processes():
    """Busy = user + nice + system + irq + softirq (not idle, iowait, steal), in seconds of
    SC_CLK_TCK ticks; less the processes' own CPU; over the wall time of all CPUs; never < 0."""
    hz, cpus = os.sysconf("SC_CLK_TCK"), os.cpu_count() or 1
    j0 = reading()
    j1 = reading(
        user=3 * hz, nice=hz, system=hz, irq=hz, softirq=hz, idle=50 * hz, iowait=9 * hz, steal=9 * hz
    )
    assert timing.other_load(j0, j1, own_cpu_s=2.0, seconds=10.0) == pytest.approx((7 - 2) / (10 * cpus))
    assert timing.other_load(j0, j1, own_cpu_s=20.0, seconds=10.0) == 0.0
    # counters that started above zero: only their growth between the readings counts
    start, later = {k: 100 * hz for k in j0}, {k: v + 100 * hz for k, v in j1.items()}
    assert timing.other_load(start, later, 2.0, 10.0) == pytest.approx((7 - 2) / (10 * cpus))


def test_a_single_jiffy_of_steal_is_all_of_that_interval():
    """One tick passed and the host took it: the steal is 1 (the floor of the divisor is one
    tick, which only guards an interval of none)."""
    before = reading(user=5)
    assert timing.steal_fraction(before, before | {"steal": 1}) == 1.0


def test_alternating_times_each_setting_once_per_round_in_turn():
    calls = []

    def one(name):
        calls.append(name)
        return float(len(calls))

    times = timing.alternating(["a", "b", "c"], 2, one)
    assert calls == ["a", "b", "c", "a", "b", "c"]
    assert times == {"a": [1.0, 4.0], "b": [2.0, 5.0], "c": [3.0, 6.0]}
    assert timing.median([3.0, 1.0, 2.0]) == 2.0 and timing.median([1.0, 2.0]) == 1.5


@pytest.mark.pipeline
def test_planned_jobs_are_the_dry_runs_job_stats_of_the_workflow():
    """A dry run of the default config (nothing run yet in the checkout's results, or some) schedules
    as many analyse jobs as simulate jobs, at most one per case and reference: the Job stats
    table's counts, 'total' left out."""
    from forcechains.config import build
    from forcechains.config.variants import cases

    jobs = timing.planned_jobs(None)
    config = build.load(timing.ROOT / "config" / "config.yaml")
    n = len(cases(config))
    assert "total" not in jobs and jobs["all"] == 1
    references = len(config["order_reference"]["D_size"]) * len(config["seeds"])  # the amorphous reference
    assert jobs.get("simulate", 0) == jobs.get("analyse", 0) <= n + references
