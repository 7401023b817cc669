# expect: 9:18: actuator.max_frequency: '5 kN' is a force; expected a frequency such as '5 kHz'
name: actuator kind
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
actuator:
  max_frequency: 5 kN
