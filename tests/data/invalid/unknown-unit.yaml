# expect: 5:9: stroke: '25 mikrons': unknown unit 'mikrons'
name: unknown unit
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 mikrons
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
