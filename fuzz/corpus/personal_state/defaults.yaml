version: 1
person: p-1.a
noise_floor: 0.3
threshold: 4
gain_scale: 1
push_level: 15
sessions: 0
pushing_seconds: 0
