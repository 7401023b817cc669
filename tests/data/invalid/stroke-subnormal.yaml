# expect: 5:9: stroke: '5e-324 m' is out of range: must be at least 1 pm (1e-12 m), at most 1 m
name: a stroke of the smallest float
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 5e-324 m
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
