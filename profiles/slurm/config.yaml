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
set-resources:
  report:
    runtime: 15
    mem_mb: 1000
