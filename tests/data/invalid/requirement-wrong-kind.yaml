# expect: 9:17: requirements.min_velocity: '30 mm' is a length; expected a velocity such as '30 mm/s'
name: requirement kind
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  min_velocity: 30 mm
