# problems: 4
# expect: 6:1: base: unknown key; expected one of: name, description, rod_mass, slider_mass, stroke, contact_force, friction, orientation, gravity, drive, actuator, requirements
# expect: 6:7: base: anchors (&base) are not allowed; write the value out
# expect: 14:1: friction.static: required; add it, e.g. 'static: 0.176'
# expect: 15:3: friction.<<: merge keys are not read (YAML 1.2 has none); write the keys of &base (line 6) out here
base: &base
  dynamic: 0.16
  statc: 0.176
name: A merge key, which YAML 1.2 has not; friction.dynamic, which it would merge, is not said to be missing
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction:
  <<: *base
