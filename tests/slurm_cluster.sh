# shellcheck shell=bash disable=SC2034  # slurm_cluster_why is read by the scripts that source this
# A single-node Slurm cluster in a folder of its own, for tests/slurm_farm_test.sh and
# tests/bench/farm_bench.sh (sourced: `source tests/slurm_cluster.sh; slurm_cluster_start DIR`).
# Debian's packages (munge, slurmctld, slurmd, slurm-client: setup.sh installs them for these
# only), run as root, with everything they keep (munge key and socket, state, spool, logs, pid
# files) in DIR and on ports nobody listens on, so that it touches nothing of a real cluster on the
# machine and two runs side by side do not meet. The clients find it through $SLURM_CONF.
#   slurm_cluster_start DIR   starts it; on failure returns 1 with one line in $slurm_cluster_why
#   slurm_cluster_stop        stops every daemon it started (idempotent: for an EXIT trap)

slurm_cluster_pids=()
slurm_cluster_why=

# A TCP port on 127.0.0.1 that nothing listens on (ss, iproute2).
slurm_free_port() {
  local port
  for _ in $(seq 50); do
    port=$((20000 + RANDOM % 20000))
    if ! ss -Htln "sport = :$port" | grep -q .; then
      echo "$port"
      return 0
    fi
  done
  return 1
}

# Waits until the command $2... succeeds (what a daemon's start takes varies); fails at once when
# a daemon started here has exited, or after $1 seconds.
slurm_wait_for() {
  local deadline=$((SECONDS + $1)) pid
  shift
  until "$@" >/dev/null 2>&1; do
    for pid in "${slurm_cluster_pids[@]}"; do kill -0 "$pid" 2>/dev/null || return 1; done
    ((SECONDS < deadline)) || return 1
    sleep 0.2
  done
}

slurm_cluster_start() {
  local dir=$1 program
  slurm_cluster_why=
  if [[ $(id -u) -ne 0 ]]; then
    slurm_cluster_why="not root: slurmd must run as root to start jobs as their user"
    return 1
  fi
  for program in munged slurmctld slurmd sbatch squeue scontrol ss; do
    if ! command -v "$program" >/dev/null; then
      slurm_cluster_why="$program is not installed (setup.sh installs munge and slurm-wlm as root)"
      return 1
    fi
  done
  mkdir -p "$dir"/{munge,socket,state,spool,log}
  # munged refuses a key that others may read and a socket that others cannot reach (so every
  # folder above DIR must be searchable by all).
  chmod 755 "$dir" "$dir/socket"
  chmod 700 "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  local socket=$dir/socket/munge.socket
  munged --foreground --socket="$socket" --key-file="$dir/munge/munge.key" --log-file="$dir/log/munged.log" \
    --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/munged.seed" >>"$dir/log/munged.out" 2>&1 &
  slurm_cluster_pids+=($!)
  if ! slurm_wait_for 20 munge --no-input --socket="$socket"; then
    slurm_cluster_why="munged did not start: $(grep -h Error "$dir"/log/munged.* | tail -n1)"
    return 1
  fi

  local ctld_port slurmd_port
  if ! ctld_port=$(slurm_free_port) || ! slurmd_port=$(slurm_free_port); then
    slurm_cluster_why="no free TCP port for slurmctld and slurmd"
    return 1
  fi
  # A requeued job waits cred_expire seconds (120 by default, 5 at least) and then the scheduler's next pass
  # (every sched_interval, 60 s by default) before it starts again.
  # The node is this machine under a name of our own (slurmd -N), reached over loopback, with all
  # its CPUs. No cgroups (proctrack/linuxproc, task/none) and no accounting: nothing that needs
  # more of the machine than a folder and two ports.
  export SLURM_CONF=$dir/slurm.conf
  cat >"$SLURM_CONF" <<EOF
ClusterName=previs-test
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket,cred_expire=5
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=2
ReturnToService=2
MailProg=/bin/true
PlugStackConfig=$dir/plugstack.conf
NodeName=farm-node NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=farm Nodes=farm-node Default=YES MaxTime=INFINITE State=UP
EOF
  : >"$dir/plugstack.conf"  # not the machine's /etc/slurm/plugstack.conf and its plugins

  # In the foreground (-D) so that their ids are ours to stop; what they print besides their logs
  # goes beside them.
  slurmctld -D -i -f "$SLURM_CONF" >"$dir/log/slurmctld.out" 2>&1 &
  slurm_cluster_pids+=($!)
  slurmd -D -N farm-node -f "$SLURM_CONF" >"$dir/log/slurmd.out" 2>&1 &
  slurm_cluster_pids+=($!)
  if ! slurm_wait_for 60 slurm_node_idle; then
    slurm_cluster_why="the node did not come up: $(tail -n1 "$dir/log/slurmctld.log" 2>/dev/null) / $(tail -n1 "$dir/log/slurmd.log" 2>/dev/null)"
    return 1
  fi
}

slurm_no_jobs() { [[ -z $(squeue -h -o %i) ]]; }
slurm_node_idle() { [[ $(sinfo -h -n farm-node -o %t) == idle ]]; }

slurm_cluster_stop() {
  local pid
  # Jobs first: slurmstepd and the job's processes outlive a stopped slurmd.
  if ((${#slurm_cluster_pids[@]} == 3)); then
    scancel --user="$(id -un)" 2>/dev/null || true
    slurm_wait_for 30 slurm_no_jobs || true
  fi
  for pid in "${slurm_cluster_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${slurm_cluster_pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  slurm_cluster_pids=()
}
