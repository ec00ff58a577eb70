# Cluster runs: snakemake --profile profiles/slurm (README.md, "Running on a cluster").
# Needs the SLURM executor plugin: python -m pip install -e ".[cluster]"
executor: slurm
jobs: 100
latency-wait: 60
rerun-triggers: [mtime, params, input, code]
rerun-incomplete: true
# Each rule declares threads and resources (mem_mb, runtime in minutes) from measured peaks,
# so a job's allocation is the rule's own; only the partition is left to the cluster.
default-resources:
  slurm_partition: "standard"   # set to your cluster's partition
