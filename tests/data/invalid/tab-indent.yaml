# expect: 4:1: invalid YAML: a tab indents this line; YAML indents with spaces only
name: tabs
friction:
	dynamic: 0.16
