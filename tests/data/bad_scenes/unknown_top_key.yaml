# Intentional error: misspelt section name.
# expect: tests/data/bad_scenes/unknown_top_key.yaml:3: field 'airfame': unknown key; did you mean 'airframe'?
airfame:
  mass_kg: 0.5
