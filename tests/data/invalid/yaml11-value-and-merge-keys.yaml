# expect: 6:9: stroke: '=' does not start with a number; expected a length such as '25 um'
# expect: 9:1: <<: merge keys are not read (YAML 1.2 has none); write the keys of the mapping of line 9 out here
name: YAML 1.1 value and merge keys are text
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: =
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
<<: {stroke: 25 um}
