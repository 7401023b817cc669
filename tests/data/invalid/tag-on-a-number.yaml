# problems: 1
# expect: 11:20: drive.slip_slip_kappa: tags (tag:yaml.org,2002:float) are not allowed; write the plain value
# (and not also that 2.0 was quoted: the tag is the one problem)
name: Tagged number
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  slip_slip_kappa: !!float 2.0
