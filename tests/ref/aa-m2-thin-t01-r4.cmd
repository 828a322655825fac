# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W160 +H120 +A0.1 +AM2 +R4 -J +FN +O../ref/aa-m2-thin-t01-r4.png aa-m2-thin-t01-r4.pov
