# expect: 4:1: invalid YAML: found character that cannot start any token
name: tabs
friction:
	dynamic: 0.16
