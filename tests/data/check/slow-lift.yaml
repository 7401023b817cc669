# yaml-language-server: $schema=../../../schema/motor.schema.json
# FAIL: lifting is slower than lowering, and the required mode misses 60 mm/s going up.
name: Vertical lift, too slow upwards
rod_mass: 4 g
slider_mass: 6 g
stroke: 30 um
contact_force: 2 N
friction:
  dynamic: 0.15
  static: 0.18
orientation: 90 deg
drive:
  slip_slip_kappa: 2.5
actuator:
  max_acceleration: 150 m/s^2
requirements:
  min_velocity: 60 mm/s
  mode: continuous-slip-slip
  direction: both
