# expect: 9:17: requirements.min_velocity: 30 has no unit; write it with one, such as '30 m/s' or '30 mm/s'
name: requirement-bare-velocity
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  min_velocity: 30
