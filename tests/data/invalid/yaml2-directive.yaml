# expect: 2:1: %YAML 2.0: motor files are read as YAML 1.2 (where yes and no are text and 010 is ten); remove the directive or write '%YAML 1.2'
%YAML 2.0
---
name: YAML 2.0 directive
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 10 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
