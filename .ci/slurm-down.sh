#!/usr/bin/env bash
# Stop the single-host SLURM cluster started by .ci/slurm-up.sh.
pkill -x slurmd 2>/dev/null || true
pkill -x slurmctld 2>/dev/null || true
pkill -x munged 2>/dev/null || true
rm -f /run/forcechains-slurm-up
exit 0
