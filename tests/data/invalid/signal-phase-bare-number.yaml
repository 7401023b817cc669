# expect: 13:12: drive.signal.phase: 90 has no unit; write it with one, such as '90 rad' or '90 deg'
# problems: 1
name: signal case
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  signal:
    type: two-sine
    ratio: 0.5
    phase: 90
