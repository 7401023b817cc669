# expect: 15:17: requirements.min_velocity: '60 mm/s%' has a pure number in its unit, percent (0.01); expected a velocity such as '30 mm/s'
# A '%' after the unit was multiplied in: the limit read as 0.6 mm/s, which the motor met.
name: Vertical lift, a percent after its limit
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
requirements:
  min_velocity: 60 mm/s%
  mode: continuous-slip-slip
  direction: both
