# expect: 5:9: stroke: '1e999 um' is out of range: must be at least 1 pm (1e-12 m), at most 1 m
name: infinite stroke
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 1e999 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
