format_version: 1
id: e000
clutter: N
noise: false
objects: []
