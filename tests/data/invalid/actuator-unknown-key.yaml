# expect: 10:3: actuator.max_voltage: unknown key; expected one of: max_frequency, max_acceleration
name: actuator-unknown-key
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
actuator:
  max_frequency: 5 kHz
  max_voltage: 150 V
