# Most patients in the study pushed the front shoulders: the base drives reversed (finding 3).
version: 1
name: front_shoulders
contact: front_shoulders
orientation: reversed
backward: false
east_west: rotation
