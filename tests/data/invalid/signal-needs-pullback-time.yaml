# expect: 10:11: drive.signal.type: the pullback signal needs pullback_time; add e.g. 'pullback_time: 20 us'
name: signal case
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  signal:
    type: pullback
