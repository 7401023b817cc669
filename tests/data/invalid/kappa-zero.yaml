# expect: 9:21: drive.stick_slip_kappa: 0 is out of range: stick-slip modes need 1e-12 < kappa <= 1
name: kappa-zero
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  stick_slip_kappa: 0
