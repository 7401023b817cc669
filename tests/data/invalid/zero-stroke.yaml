# expect: 5:9: stroke: '0 um' is out of range: must be at least 1 pm (1e-12 m), at most 1 m
name: zero-stroke
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 0 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}

