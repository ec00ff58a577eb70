cores: 2
rerun-triggers: [mtime, params, input, code]
printshellcmds: true
