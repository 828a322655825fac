# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W160 +H120 +FN +O../ref/tex-black-hole-repeat.png tex-black-hole-repeat.pov
