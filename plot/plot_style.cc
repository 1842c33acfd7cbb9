// (placeholder translation unit so the library exists before its first block lands)
