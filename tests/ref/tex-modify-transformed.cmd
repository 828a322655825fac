# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W320 +H240 +L/usr/share/povray-3.7/include +FN +O../ref/tex-modify-transformed.png tex-modify-transformed.pov
