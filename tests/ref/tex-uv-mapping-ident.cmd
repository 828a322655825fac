# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W160 +H120 +FN +O../ref/tex-uv-mapping-ident.png tex-uv-mapping-ident.pov
