# expect: 10:20: drive.slip_slip_kappa: kappa is a plain number such as 2.0, not '1,000'; write 1.000 or 1000 (a decimal point, not a comma, and none between thousands), though 1.000 is out of range: slip-slip modes need 1 < kappa <= 1e12
# (of the two readings, the one the range refuses is said so, not left to be refused next)
name: kappa comma, one reading out of range
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  slip_slip_kappa: 1,000
