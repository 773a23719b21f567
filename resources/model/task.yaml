%YAML:1.0
---
actions:
   - { name: screw1, location: [ -210, 120, 2650 ] }
   - { name: screw2, location: [ 40, 135, 2600 ] }
   - { name: clean, location: [ 180, 60, 2700 ] }
   - { name: plug, location: [ -5, -30, 2580 ] }
cycle: [ screw1, screw2, clean, plug ]
