# The hook of inertia-calc for pre-commit (https://pre-commit.com): the staged motor files
# are validated and held to their requirements by `inertia check` (see the README,
# "Checking motor specs in CI"). By default it takes *.yaml and *.yml in a folder named
# motors/, in any case (.YAML), and passes over names that start with a dot, of files and
# of folders, as `inertia check motors/` does; set `files:` in your
# .pre-commit-config.yaml where they live elsewhere.
- id: inertia-check
  name: inertia check (motor files)
  description: Validate staged motor files and check the requirements written in them.
  entry: inertia check
  language: python
  files: (^|/)motors/([^./][^/]*/)*[^./][^/]*\.(?i:ya?ml)$
  require_serial: true
  minimum_pre_commit_version: "3.0.0"
