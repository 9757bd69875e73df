<?xml version="1.0" encoding="UTF-8"?>
<LumbarJoints source="spine fe validate, mesh=full, 2026-12-20">
  <Level joint="L1_L2" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.294268" lateral_bending="0.236891" axial_rotation="0.262028"/>
    <Stiffness unit="N*m/rad" flexion_extension="46.898547" lateral_bending="54.059362" axial_rotation="149.013640"/>
  </Level>
  <Level joint="L2_L3" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.258160" lateral_bending="0.247814" axial_rotation="0.237730"/>
    <Stiffness unit="N*m/rad" flexion_extension="53.458010" lateral_bending="51.676444" axial_rotation="164.244240"/>
  </Level>
  <Level joint="L3_L4" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.223855" lateral_bending="0.274644" axial_rotation="0.248906"/>
    <Stiffness unit="N*m/rad" flexion_extension="61.650258" lateral_bending="46.628195" axial_rotation="156.869345"/>
  </Level>
  <Level joint="L4_L5" source="FE pure moments +-7.5 N*m on L1, L5 fixed; rhythm = share of the L1-L5 rotation range; stiffness = 7.5 N*m / range (the seed Table 1 reading)">
    <Rhythm flexion_extension="0.223716" lateral_bending="0.240650" axial_rotation="0.251335"/>
    <Stiffness unit="N*m/rad" flexion_extension="61.688611" lateral_bending="53.214852" axial_rotation="155.353368"/>
  </Level>
</LumbarJoints>
