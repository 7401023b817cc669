# expect: 9:20: drive.slip_slip_kappa: kappa is a plain number such as 2.0, not '1_0'; write 10 (a YAML 1.2 number has no underscores)
name: kappa with an underscore, a number under YAML 1.1 and text under 1.2
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  slip_slip_kappa: 1_0
