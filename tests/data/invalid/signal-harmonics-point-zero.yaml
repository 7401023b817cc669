# expect: 11:16: drive.signal.harmonics: the number of harmonics is a whole number such as 5, not the number 5.0; write 5, without a decimal point or an exponent
name: signal case
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  signal:
    type: fourier
    harmonics: 5.0
