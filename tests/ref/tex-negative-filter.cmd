# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W240 +H120 +FN +O../ref/tex-negative-filter.png tex-negative-filter.pov
