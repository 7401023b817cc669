# expect: 9:21: drive.stick_slip_kappa: kappa is a plain number such as 1.0, not 'high'
name: kappa text
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  stick_slip_kappa: high
