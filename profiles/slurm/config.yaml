# SLURM cluster through snakemake-executor-plugin-slurm (2.x; installed with the test extras):
#   snakemake --profile profiles/slurm [TARGET]
# Tested end to end on a real single-node SLURM 22.05 cluster without accounting
# (tests/test_slurm.py, cluster from tools/slurm/localcluster.py).
#
# Partition and account: uncomment them under default-resources below (or in a copy of this
# directory, `--profile my-slurm`). Do NOT pass `--default-resources ...` on the command line:
# it replaces this whole list, runtime and mem_mb included.
executor: slurm
jobs: 100                   # at most this many jobs queued at once (the 2-D map has 10 chunks)

# Job status from squeue, not sacct: sacct needs the accounting database
# (AccountingStorageType=accounting_storage/none makes it answer "accounting storage is
# disabled" and snakemake would wait forever), while squeue --states=all works with and
# without it. squeue forgets a finished job after MinJobAge (SLURM's default: 300 s); the
# plugin itself switches back to sacct when MinJobAge < 3 x slurm-init-seconds-before-status-checks
# (3 x 40 s), so on a cluster with accounting and a short MinJobAge this setting is harmless too.
# The one flag to switch: --slurm-status-command sacct.
slurm-status-command: squeue

# No account: the plugin tries to guess one from sacct, warns "Unable to guess SLURM account"
# on clusters without accounting and submits without -A. Give slurm_account below only where
# the cluster requires one (the plugin checks it with sacctmgr, which needs accounting).

# Output files of a job are on a shared file system written from another node; NFS caches
# attributes up to 60 s (actimeo), so snakemake waits up to that long before calling a
# finished job's output missing. It costs nothing when the files are there.
latency-wait: 60
rerun-incomplete: true
keep-going: true
# One retry: a chunk job lost to a node failure, a preemption or an scancel is resubmitted
# once (tests/test_slurm.py cancels one while it runs). A deterministic error fails twice
# and stops there, costing one extra short job.
retries: 1

default-resources:          # every rule gets these unless set-resources says otherwise
  mem_mb: 2000              # the node needs RealMemory in slurm.conf, or --mem is refused
  runtime: 30               # minutes
  cpus_per_task: 1
  # slurm_partition: "compute"
  # slurm_account: "myaccount"
set-resources:              # per rule; the chunk rules are the ones a cluster spreads out
  readings_map_chunk: {runtime: 20, mem_mb: 1500}
  stability_test_chunk: {runtime: 30, mem_mb: 1500}
  hidden_chunk: {runtime: 60, mem_mb: 2000}
  brute_force_point: {runtime: 30, mem_mb: 1500}
  map2d_chunk: {runtime: 30, mem_mb: 1500}
  cycle_branch: {runtime: 15, mem_mb: 1500}
  scenario: {runtime: 30, mem_mb: 3000}     # writes the 16 MB time series
  auto07p_crosscheck: {runtime: 15, mem_mb: 1500}
  report: {runtime: 15, mem_mb: 1000}
