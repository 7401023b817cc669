# expect: 10:1: min_velocity: unknown key at the top level; 'min_velocity' goes under 'requirements'
# problems: 1
name: a requirement indented as a key of its own
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
min_velocity: 30 mm/s
