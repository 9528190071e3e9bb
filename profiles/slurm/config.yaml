# SLURM cluster through snakemake-executor-plugin-slurm:
#   pip install snakemake-executor-plugin-slurm   (in the test extras)
#   snakemake --profile profiles/slurm
# Set your account/partition below or with --default-resources slurm_account=... slurm_partition=...
executor: slurm
jobs: 200
latency-wait: 60
rerun-incomplete: true
keep-going: true
retries: 1
default-resources:
  mem_mb: 2000
  runtime: 30        # minutes
  cpus_per_task: 1
  # slurm_account: "myaccount"
  # slurm_partition: "compute"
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
