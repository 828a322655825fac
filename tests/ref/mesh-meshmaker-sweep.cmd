# made by tests/regen-refs in tests/scenes with POV-Ray 3.7.0.10
povray -D -J  +W160 +H120 +L/usr/share/povray-3.7/include +FN +O../ref/mesh-meshmaker-sweep.png mesh-meshmaker-sweep.pov
