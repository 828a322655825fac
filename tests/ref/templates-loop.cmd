# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W160 +H120 +FN +O../ref/templates-loop.png templates-loop.pov
