# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W120 +H90 +A0.0 +R4 -J +FN +O../ref/aa-m1-checker-t0-r4.png aa-m1-checker-t0-r4.pov
