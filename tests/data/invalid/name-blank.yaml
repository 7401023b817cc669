# expect: 2:7: name: must not be blank; e.g. 'name: My motor'
name: "   "
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  min_velocity: 30 mm/s
