# Cluster runs: snakemake --profile profiles/slurm
# Needs the SLURM executor plugin: python -m pip install snakemake-executor-plugin-slurm
executor: slurm
jobs: 100
latency-wait: 60
rerun-triggers: [mtime, params, input, code]
default-resources:
  slurm_partition: "standard"   # set to your cluster's partition
  runtime: 30                   # minutes per job
  mem_mb: 2000
  cpus_per_task: 1
