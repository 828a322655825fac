# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W320 +H240 +FN +O../ref/export-mesh2-uv.png export-mesh2-uv.pov
