#!/usr/bin/env bash
# Bring up a single-host SLURM cluster on this machine (Debian's slurm-wlm + munge), for the
# SLURM profile test. A user can read and run it to try `--profile workflow/profiles/slurm` on a
# laptop (as root; it writes /etc/slurm/slurm.conf and a munge key). No job accounting is set up:
# the profile polls jobs with squeue. Stop everything with .ci/slurm-down.sh.
set -euo pipefail
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq slurm-wlm munge >/dev/null
fi
host=$(hostname -s)
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 2048 ))
mkdir -p /etc/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm /run/munge /etc/munge
cat > /etc/slurm/slurm.conf <<CONF
ClusterName=local
SlurmctldHost=${host}
AuthType=auth/munge
SlurmUser=root
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
NodeName=${host} CPUs=$(nproc) RealMemory=${mem} State=UNKNOWN
PartitionName=local Nodes=${host} Default=YES MaxTime=INFINITE State=UP
CONF
[ -s /etc/munge/munge.key ] || dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null
chown -R munge:munge /etc/munge /run/munge 2>/dev/null || true
chmod 400 /etc/munge/munge.key
pgrep -x munged >/dev/null || runuser -u munge -- /usr/sbin/munged --force
pgrep -x slurmctld >/dev/null || slurmctld
pgrep -x slurmd >/dev/null || slurmd
for _ in $(seq 1 60); do
  sinfo -h -o %T 2>/dev/null | grep -qE "idle|mixed|alloc" && break
  sleep 1
done
sinfo -h -o %T | grep -qE "idle|mixed|alloc" || { echo "SLURM did not come up" >&2; tail -20 /var/log/slurm/*.log >&2; exit 1; }
echo "SLURM $(slurmctld -V | cut -d' ' -f2) up: partition local on ${host}"
# The mark that a cluster was started here: from now on the SLURM test fails, rather than
# skips, when the cluster is not reachable (removed by slurm-down.sh).
touch /run/forcechains-slurm-up
