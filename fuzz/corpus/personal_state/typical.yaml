# walkmate personal intent state (written by the intent estimator; do not edit)
version: 1
person: ward3_bed12
noise_floor: 0.31
threshold: 4.2
gain_scale: 1.1
push_level: 14.5
sessions: 3
pushing_seconds: 412.5
