# problems: 2
# expect: 11:20: drive.slip_slip_kappa: 0.5 is out of range: slip-slip modes need 1 < kappa <= 1e12
# expect: 12:3: drive: aliases (*n) are not allowed; write the value out
name: Alias as a key
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  slip_slip_kappa: 0.5
  *n : 3
