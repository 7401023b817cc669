# expect: 6:14: slider_mass: '1e-99999999999999999999 g' is out of range: a mass must be positive, at most 1000 kg
# expect: 7:9: stroke: '1e999999 km' is out of range: must be at least 1 pm (1e-12 m), at most 1 m
# problems: 2
name: exponents past what decimal arithmetic holds
rod_mass: 2.6 g
slider_mass: 1e-99999999999999999999 g
stroke: 1e999999 km
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
