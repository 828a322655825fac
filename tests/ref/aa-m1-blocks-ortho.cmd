# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W100 +H70 +A0.3 -J +FN +O../ref/aa-m1-blocks-ortho.png aa-m1-blocks-ortho.pov
