# rotorlab_trajectory: the file that joins sim/ and render/: its column schema (and the schema file beside
# the CSV, JSON through nlohmann/json), the table, the sampler that interpolates it for a frame, and the
# step metrics read off it.
rotorlab_library(rotorlab_trajectory DIRS trajectory PUBLIC rotorlab_core PRIVATE nlohmann_json::nlohmann_json)
