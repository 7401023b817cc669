# expect: 10:21: drive.stick_slip_kappa: 1.2 is out of range: stick-slip modes need 1e-12 < kappa <= 1
# expect: 11:20: drive.slip_slip_kappa: 1 is out of range: slip-slip modes need 1 < kappa <= 1e12
name: kappas swapped
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  stick_slip_kappa: 1.2
  slip_slip_kappa: 1
