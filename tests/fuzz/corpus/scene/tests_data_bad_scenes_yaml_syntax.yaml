# Intentional error: an unclosed list.
# expect: tests/data/bad_scenes/yaml_syntax.yaml:
# expect: YAML syntax error
initial:
  position: [0, 0, 1
simulation:
  duration_s: 1
