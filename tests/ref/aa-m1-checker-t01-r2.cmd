# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W160 +H120 +A0.1 +R2 -J +FN +O../ref/aa-m1-checker-t01-r2.png aa-m1-checker-t01-r2.pov
