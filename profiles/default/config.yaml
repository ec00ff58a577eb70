# Plain `snakemake` (the README's command) uses this profile.
cores: 2
rerun-triggers: [mtime, params, input, code]
# Resume after any interrupt with the same command: outputs left incomplete by Ctrl-C, SIGTERM or a killed job
# are rebuilt, and the lock of a killed run does not block the next one (run one workflow per folder at a time;
# every output is written atomically, so a second run could only repeat work, never corrupt a file).
rerun-incomplete: true
nolock: true
printshellcmds: true
# two cores: the greedy scheduler picks as well as the ILP one without solving a linear program per step
scheduler: greedy
report-stylesheet: workflow/report/style.css
