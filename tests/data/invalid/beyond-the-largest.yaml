# expect: 6:11: rod_mass: '2 t' is out of range: a mass must be positive, at most 1000 kg
# expect: 8:9: stroke: '2 m' is out of range: must be at least 1 pm (1e-12 m), at most 1 m
# expect: 9:16: contact_force: '1e300 N' is out of range: F_M must not be negative (0 N only for a slider resting on the rod), at most 1 MN
# problems: 3
name: beyond every bound
rod_mass: 2 t
slider_mass: 1.4 g
stroke: 2 m
contact_force: 1e300 N
friction: {dynamic: 0.16, static: 0.176}
