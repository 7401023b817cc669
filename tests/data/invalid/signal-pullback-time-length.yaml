# expect: 11:20: drive.signal.pullback_time: '20 um' is a length; expected a time such as '2 ms'
name: signal case
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  signal:
    type: pullback
    pullback_time: 20 um
