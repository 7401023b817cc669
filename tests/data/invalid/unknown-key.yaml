# expect: 6:1: strok: unknown key; did you mean 'stroke'?
# expect: 1:1: stroke: required; add it, e.g. 'stroke: 25 um'
name: typo
rod_mass: 2.6 g
slider_mass: 1.4 g
strok: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
