<?xml version="1.0" encoding="UTF-8"?>
<LumbarJoints source="spine fe validate, mesh=full, 2026-12-20">
  <Level joint="L1_L2" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.283976" lateral_bending="0.239808" axial_rotation="0.258849"/>
    <Stiffness unit="N*m/rad" flexion_extension="46.738757" lateral_bending="43.772041" axial_rotation="126.220200"/>
  </Level>
  <Level joint="L2_L3" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.251425" lateral_bending="0.252942" axial_rotation="0.239012"/>
    <Stiffness unit="N*m/rad" flexion_extension="52.789874" lateral_bending="41.499281" axial_rotation="136.695827"/>
  </Level>
  <Level joint="L3_L4" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.232420" lateral_bending="0.268800" axial_rotation="0.242537"/>
    <Stiffness unit="N*m/rad" flexion_extension="57.106556" lateral_bending="39.050994" axial_rotation="134.709249"/>
  </Level>
  <Level joint="L4_L5" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.232180" lateral_bending="0.238450" axial_rotation="0.259602"/>
    <Stiffness unit="N*m/rad" flexion_extension="57.165510" lateral_bending="44.021353" axial_rotation="125.854272"/>
  </Level>
</LumbarJoints>
