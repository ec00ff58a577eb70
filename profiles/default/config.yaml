cores: 2
rerun-triggers: [mtime, params, input, code]
printshellcmds: true
report-stylesheet: workflow/report/style.css
