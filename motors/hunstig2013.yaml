# yaml-language-server: $schema=../schema/motor.schema.json
name: Hunstig 2013 test motor
description: Fixed-actuator inertia motor, table 1 of the paper
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um              # x_R,max
contact_force: 1 N         # F_M, the additional normal force
friction:
  dynamic: 0.16            # mu_d
  static: 0.176            # mu_0 = 1.1 mu_d
orientation: 0 deg         # gamma
gravity: 9.81 m/s^2
drive:
  stick_slip_kappa: 1.0    # stick-slip modes need 0 < kappa <= 1
  slip_slip_kappa: 2.0     # slip-slip modes need kappa > 1
