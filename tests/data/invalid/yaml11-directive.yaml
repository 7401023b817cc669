# expect: 3:1: %YAML 1.1: motor files are read as YAML 1.2 (where yes and no are text and 010 is ten); remove the directive or write '%YAML 1.2'
# (under YAML 1.1 the stroke would be 8 um, under 1.2 it is 10 um)
%YAML 1.1
---
name: YAML 1.1 directive
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 010 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
