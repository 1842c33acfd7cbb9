# Intentional error: misspelt key inside a section.
# expect: tests/data/bad_scenes/unknown_airframe_key.yaml:5: field 'airframe.thrust_factr': unknown key; did you mean 'thrust_factor'?
airframe:
  preset: quad_x
  thrust_factr: 5.57e-6
