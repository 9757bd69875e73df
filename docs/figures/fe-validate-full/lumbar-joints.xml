<?xml version="1.0" encoding="UTF-8"?>
<LumbarJoints source="spine fe validate, mesh=full, 2026-12-20">
  <Level joint="L1_L2" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.295393" lateral_bending="0.234653" axial_rotation="0.260593"/>
    <Stiffness unit="N*m/rad" flexion_extension="46.833732" lateral_bending="55.928397" axial_rotation="151.370296"/>
  </Level>
  <Level joint="L2_L3" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.259995" lateral_bending="0.247472" axial_rotation="0.237322"/>
    <Stiffness unit="N*m/rad" flexion_extension="53.210029" lateral_bending="53.031340" axial_rotation="166.213447"/>
  </Level>
  <Level joint="L3_L4" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.222459" lateral_bending="0.275793" axial_rotation="0.249402"/>
    <Stiffness unit="N*m/rad" flexion_extension="62.188452" lateral_bending="47.585654" axial_rotation="158.162335"/>
  </Level>
  <Level joint="L4_L5" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.222153" lateral_bending="0.242081" axial_rotation="0.252683"/>
    <Stiffness unit="N*m/rad" flexion_extension="62.274152" lateral_bending="54.212298" axial_rotation="156.108676"/>
  </Level>
</LumbarJoints>
