// scry-test: +W160 +H120
// sphere { SphereId ... }: a copy of the identified object.
#declare S = sphere { 0, 1 }
sphere { S }
