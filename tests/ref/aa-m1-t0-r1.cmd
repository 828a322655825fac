# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W160 +H120 +A0.0 +R1 -J +FN +O../ref/aa-m1-t0-r1.png aa-m1-t0-r1.pov
