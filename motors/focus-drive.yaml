# yaml-language-server: $schema=../schema/motor.schema.json
name: Inclined lens focus drive
description: Lens holder on a rod tilted by 30 deg; must focus in and out alike
rod_mass: 0.4 g
slider_mass: 0.9 g           # the lens holder
stroke: 10 um
contact_force: 0.35 N        # F_M, from a leaf spring
friction:
  dynamic: 0.2
  static: 0.24
orientation: 30 deg          # gamma: climbing in the positive direction
drive:
  stick_slip_kappa: 1.0
  slip_slip_kappa: 1.5
actuator:
  max_frequency: 4 kHz
  max_acceleration: 1000 m/s^2
requirements:
  min_velocity: 30 mm/s
  min_smoothness: 1.5
  max_frequency: 3 kHz       # keep the drive signal away from an audible resonance
  direction: both
