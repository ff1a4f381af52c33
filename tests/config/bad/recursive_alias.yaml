# A vehicle whose rotor map contains itself through an alias: 11 bytes that used to crash every
# config loader with unbounded recursion. Rejected at the alias.
name: broken
mass: 1.5
rotor: &rotor
  force_constant: 8.54858e-06
  again: *rotor
