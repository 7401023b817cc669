# expect: 9:21: drive.stick_slip_kappa: kappa is a plain number such as 1.0, not '1_0'; write 10 (a YAML 1.2 number has no underscores), though 10 is out of range: stick-slip modes need 1e-12 < kappa <= 1
# (the number to write is said to be out of range too: not followed only to be refused next)
# expect: 10:20: drive.slip_slip_kappa: kappa is a plain number such as 2.0, not '1,500'; write 1.500 or 1500 (a decimal point, not a comma, and none between thousands)
name: Underscore kappa
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
drive:
  stick_slip_kappa: 1_0
  slip_slip_kappa: 1,500
friction: {dynamic: 0.16, static: 0.176}
contact_force: 1 N
