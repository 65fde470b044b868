# An unclosed flow map: the file cannot be read past it, so the syntax error is its one problem
# (the bad values after it are not reported).
version: 1
name: syntax_error
map: ../../../../maps/aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0
mode: asisted
duration: -3
