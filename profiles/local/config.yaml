# Local runs on a workstation: `snakemake --profile profiles/local`
cores: 2
rerun-incomplete: true
keep-going: true
printshellcmds: true
show-failed-logs: true
