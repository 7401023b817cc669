# expect: 10:11: drive.signal.type: 'fourir' is not one of ideal, pullback, fourier or two-sine; did you mean 'fourier'?
name: signal case
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  signal:
    type: fourir
    harmonics: 5
