# expect: 9:27: drive.stick_slip_kappa: 1.0000001 is out of range: stick-slip modes need 1e-12 < kappa <= 1
# (the digits that make it more than 1 are shown, not '1 is out of range')
name: Kappa just above one
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive: {stick_slip_kappa: 1.0000001}
