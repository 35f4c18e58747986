# Local defaults for `snakemake --profile profiles/default` (used by `make study`).
cores: all
printshellcmds: true
keep-going: false
rerun-incomplete: true
show-failed-logs: true
latency-wait: 5
# one YADE case per core: two cases side by side at one thread each beat one case at two
default-resources:
  mem_mb: 2000
  runtime: 60
