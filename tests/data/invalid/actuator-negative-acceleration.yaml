# expect: 9:21: actuator.max_acceleration: '-3000 m/s^2' is out of range: must be positive
name: actuator-negative-acceleration
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
actuator:
  max_acceleration: -3000 m/s^2
