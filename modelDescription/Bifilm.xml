<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Bifilm"
  guid="{7875dca6-a05a-52f3-892c-f7c50eae7346}"
  description="Bifilm-scale fluid-structure interaction by the Immersed Element-Free Galerkin method: a Q4 penalty/SUPG Navier-Stokes fluid on a fixed mesh, a meshfree EFG solid (tracer, rigid, Hooke or neo-Hooke) moving on top of it, coupled by moving least squares; far-field velocities on an 11 x 21 grid as wall data (PHYSICS.md part B)"
  version="0.1.0"
  generationTool="castfmu-fmi2 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Bifilm"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="J/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="W/m">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="W/m2">
      <BaseUnit kg="1" s="-3"/>
    </Unit>
    <Unit name="W/(m.K)">
      <BaseUnit kg="1" m="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="W/(m2.K)">
      <BaseUnit kg="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="1/K">
      <BaseUnit K="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events: instantiation, initialization, reset, FMU states"/>
    <Category name="logStatusWarning" description="Messages of functions returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of functions returning fmi2Discard (a step not completed)"/>
    <Category name="logStatusError" description="Messages of functions returning fmi2Error (logged unless switched off explicitly)"/>
    <Category name="logStatusFatal" description="Messages of functions returning fmi2Fatal (logged unless switched off explicitly)"/>
    <Category name="logAll" description="Every category"/>
    <Category name="logSolver" description="Solver progress: internal coupled steps, stable step, far-field updates"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.125" stepSize="0.0025"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="domain.width" valueReference="1000" description="Fluid domain width along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="domain.height" valueReference="1001" description="Fluid domain height along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.02"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="mesh.nx" valueReference="1002" description="Fluid Q4 elements along x (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2000" start="0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="mesh.ny" valueReference="1003" description="Fluid Q4 elements along y (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2000" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="mesh.grading_x" valueReference="1004" description="Last/first element width ratio along x, geometric (0 = from preset, uniform)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="mesh.grading_y" valueReference="1005" description="Last/first element height ratio along y, geometric (0 = from preset, uniform)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="fluid.density" valueReference="1006" description="Fluid density rho_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.1" max="100000.0" start="8800.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="fluid.viscosity" valueReference="1007" description="Fluid dynamic viscosity mu" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="1e-6" max="10000.0" start="0.002"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="fluid.penalty" valueReference="1008" description="Penalty lambda of p = -lambda div v (0 = 1e6 max(mu, rho_f U d), U the C_D = 1 terminal speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="solid.shape" valueReference="1009" description="Solid shape (0 = disk, 1 = square, 2 = ring)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="solid.size" valueReference="1010" description="Disk diameter, square side or ring outer length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.002"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="solid.centre_x" valueReference="1011" description="Initial centre of the solid, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="solid.centre_y" valueReference="1012" description="Initial centre of the solid, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.015"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="solid.rings" valueReference="1013" description="Particle rings of a disk, 1 + 3 r (r + 1) particles (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="60" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="solid.per_side" valueReference="1014" description="Particles per side of a square (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="200" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="solid.support" valueReference="1015" description="MLS support factor d_max of the solid, d = d_max h_s (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="4.0" start="0.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="solid.density" valueReference="1016" description="Solid density rho_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.1" max="100000.0" start="12000.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="solid.youngs_modulus" valueReference="1017" description="Young&apos;s modulus E of the solid" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.001" max="1000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="solid.poisson" valueReference="1018" description="Poisson&apos;s ratio nu of the solid (plane strain)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.5" start="0.3"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="solid.material" valueReference="1019" description="Constitutive model of an elastic solid (0 = hooke, 1 = neo_hooke)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="coupling.mode" valueReference="1020" description="What the solid is: passive tracer, rigid body, elastic, or fixed (held at rest) (0 = tracer, 1 = rigid, 2 = elastic, 3 = fixed)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="1"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="coupling.scheme" valueReference="1021" description="Coupling time integration (0 = explicit, 1 = implicit)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="coupling.safety" valueReference="1022" description="Fraction of the stability limit the internal step takes (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="coupling.max_step" valueReference="1023" description="Upper bound of the internal coupled step (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="coupling.fluid_support" valueReference="1024" description="MLS support factor over the fluid nodes for interpolation (3.18) and distribution (3.21) (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="6.0" start="0.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="gravity.x" valueReference="1025" description="Gravity, x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="gravity.y" valueReference="1026" description="Gravity, y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="-10000.0" max="10000.0" start="-9.81"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="numerics.preset" valueReference="1027" description="Speed/accuracy preset: mesh, particles, supports, step bound and tolerances where not given (0 = fast, 1 = balanced, 2 = accurate)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="numerics.nonlinear" valueReference="1028" description="Fluid advection nonlinearity per step (0 = from preset, 1 = picard, 2 = linearised)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="numerics.time_scheme" valueReference="1029" description="Fluid time scheme: backward Euler (first order) or variable-step BDF2 (second order, its first step backward Euler) (0 = backward_euler, 1 = bdf2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="numerics.fluid_tolerance" valueReference="1030" description="Picard tolerance on the relative velocity change (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="0.1" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="numerics.fluid_max_iterations" valueReference="1031" description="Picard iteration cap per step (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1000" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="numerics.max_substeps" valueReference="1032" description="Most internal coupled steps one fmi2DoStep may take: a longer communication step is discarded before it starts, the state untouched, so that a master bounds the work of a call and halves its step (0 = unlimited)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="run.end" valueReference="1033" description="End time of a native run" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000.0" start="0.125"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="farfield.enabled" valueReference="1034" description="Use the farfield.u[i,j], farfield.v[i,j] inputs as wall velocities (off: closed no-slip box)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="physics.thermal" valueReference="1035" description="Heat: the energy equation on the fluid mesh with its Boussinesq buoyancy (3.4) (off: isothermal, no temperature computed)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="thermal.conductivity" valueReference="1036" description="Thermal conductivity kappa of the liquid" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m.K)" min="0.1" max="2000.0" start="20.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="thermal.specific_heat" valueReference="1037" description="Specific heat c of the liquid" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" min="50.0" max="10000.0" start="180.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="thermal.expansion" valueReference="1038" description="Thermal expansion coefficient beta_T of the buoyancy -rho_f beta_T (T - T_ref) g" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/K" min="0.0" max="0.01" start="0.00012"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="thermal.initial_temperature" valueReference="1039" description="Initial temperature T0 of the liquid" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="550.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="thermal.initial_from_farfield" valueReference="1040" description="Start the liquid at the far field&apos;s temperature farfield.T (bilinear over the grid) instead of the uniform initial_temperature" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="thermal.reference_temperature" valueReference="1041" description="Reference temperature T_ref at which the buoyancy vanishes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="550.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="thermal.preheat" valueReference="1042" description="Pre-heat: the liquid convects this long before the solid is placed (thesis ch. IV: 1 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="thermal.left.kind" valueReference="1043" description="Thermal condition of the wall (0 = insulated, 1 = fixed, 2 = convective, 3 = flux, 4 = farfield)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="thermal.left.temperature" valueReference="1044" description="Wall temperature (kind = fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="550.0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="thermal.left.htc" valueReference="1045" description="Heat-transfer coefficient to the ambient (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="thermal.left.ambient" valueReference="1046" description="Ambient temperature (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="550.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="thermal.left.heat_flux" valueReference="1047" description="Heat flux into the liquid (kind = flux)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/m2" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="thermal.right.kind" valueReference="1048" description="Thermal condition of the wall (0 = insulated, 1 = fixed, 2 = convective, 3 = flux, 4 = farfield)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="thermal.right.temperature" valueReference="1049" description="Wall temperature (kind = fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="550.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="thermal.right.htc" valueReference="1050" description="Heat-transfer coefficient to the ambient (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="thermal.right.ambient" valueReference="1051" description="Ambient temperature (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="550.0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="thermal.right.heat_flux" valueReference="1052" description="Heat flux into the liquid (kind = flux)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/m2" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="thermal.bottom.kind" valueReference="1053" description="Thermal condition of the wall (0 = insulated, 1 = fixed, 2 = convective, 3 = flux, 4 = farfield)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="thermal.bottom.temperature" valueReference="1054" description="Wall temperature (kind = fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="550.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="thermal.bottom.htc" valueReference="1055" description="Heat-transfer coefficient to the ambient (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="thermal.bottom.ambient" valueReference="1056" description="Ambient temperature (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="550.0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="thermal.bottom.heat_flux" valueReference="1057" description="Heat flux into the liquid (kind = flux)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/m2" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="thermal.top.kind" valueReference="1058" description="Thermal condition of the wall (0 = insulated, 1 = fixed, 2 = convective, 3 = flux, 4 = farfield)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="thermal.top.temperature" valueReference="1059" description="Wall temperature (kind = fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="550.0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="thermal.top.htc" valueReference="1060" description="Heat-transfer coefficient to the ambient (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="thermal.top.ambient" valueReference="1061" description="Ambient temperature (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="550.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="thermal.top.heat_flux" valueReference="1062" description="Heat flux into the liquid (kind = flux)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/m2" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="channel.enabled" valueReference="1063" description="Parabolic inflow on the left wall, outflow on the right, no slip top and bottom (off: closed box)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="channel.mean_speed" valueReference="1064" description="Mean inflow speed of the parabolic profile (centre line 3/2 of it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="channel.outflow" valueReference="1065" description="Outflow condition of the right wall (0 = do_nothing, 1 = parallel)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="reference.speed" valueReference="1066" description="Reference speed U of C = 2F/(rho_f U^2 L) (0 = channel.mean_speed when the channel is on, else no coefficients)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="reference.length" valueReference="1067" description="Reference length L of the force coefficients (0 = solid.size)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="refinement.levels" valueReference="1068" description="Halvings of the fluid spacing over a patch that follows the solid (0 = no refinement) (0 = no refinement)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="8" start="0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="refinement.margin" valueReference="1069" description="Base cells between the solid&apos;s bounding box and the refined patch&apos;s edge (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="solid.width" valueReference="1070" description="Outer width of a ring (shape ring; thesis ch. V: 0.2 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0002"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="solid.wall" valueReference="1071" description="Wall thickness of a ring (shape ring; thesis ch. V: 20 um)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="2e-5"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="solid.layers" valueReference="1072" description="Particle rows across a ring&apos;s wall (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="40" start="0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="solid.centroid_x" valueReference="1" description="Centroid of the solid (area-weighted particle mean), x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="solid.centroid_y" valueReference="2" description="Centroid of the solid, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="solid.velocity_x" valueReference="3" description="Mean velocity of the solid, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="solid.velocity_y" valueReference="4" description="Mean velocity of the solid, y (negative when falling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="solid.rotation" valueReference="5" description="Rotation angle of the solid since the start (counter-clockwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="solid.angular_velocity" valueReference="6" description="Angular velocity of the solid" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="solid.area" valueReference="7" description="Current area of the solid (per metre of depth: m2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="solid.area_change" valueReference="8" description="(A - A0)/A0: incompressibility error of the solid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="solid.frontal_width" valueReference="9" description="Width of the solid across the fall (x extent of the particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="solid.max_strain" valueReference="10" description="Largest principal strain magnitude over the Gauss points" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="fluid.max_speed" valueReference="11" description="Largest nodal speed of the fluid" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="flow.reynolds" valueReference="12" description="Reynolds number rho_f |v| d0 / mu of the solid" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="coupling.action_reaction_residual" valueReference="13" description="Relative residual of the total force on fluid + solid in the last step (action-reaction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="solver.stable_step" valueReference="14" description="The internal step the coupling scheme would take now" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="solver.time" valueReference="15" description="Simulated time reached by the model" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="solver.substeps" valueReference="16" description="Internal coupled steps taken since the start" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="solid.force_x" valueReference="17" description="Hydrodynamic force on the solid beyond hydrostatics, x (per metre of depth), from the interaction force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="solid.force_y" valueReference="18" description="Hydrodynamic force on the solid beyond hydrostatics, y (per metre of depth), from the interaction force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="solid.torque" valueReference="19" description="Hydrodynamic torque on the solid about its centroid (N m per metre of depth), counter-clockwise" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="solid.drag_coefficient" valueReference="20" description="2 force_x / (rho_f U^2 L) with reference.speed U and reference.length L (0 without a reference speed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="solid.lift_coefficient" valueReference="21" description="2 force_y / (rho_f U^2 L) (0 without a reference speed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="solid.force_cv_x" valueReference="22" description="The same force from a control-volume momentum balance around the solid, x (cross-check)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="solid.force_cv_y" valueReference="23" description="The same force from a control-volume momentum balance around the solid, y (cross-check)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="solid.pressure_difference" valueReference="24" description="p(front) - p(back): the pressure at the solid&apos;s left edge minus its right edge on its centre line" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="solid.temperature" valueReference="40" description="Temperature of the liquid at the solid&apos;s centroid, the solid&apos;s own (physics.thermal; 0 when off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="thermal.heat_content" valueReference="41" description="Heat content of the domain, integral of rho c T (physics.thermal; 0 when off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J/m"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="thermal.wall_heat_flow_bottom" valueReference="42" description="Heat entering the liquid through the bottom wall in the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="W/m"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="thermal.wall_heat_flow_top" valueReference="43" description="Heat entering the liquid through the top wall in the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="W/m"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="thermal.wall_heat_flow_left" valueReference="44" description="Heat entering the liquid through the left wall in the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="W/m"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="thermal.wall_heat_flow_right" valueReference="45" description="Heat entering the liquid through the right wall in the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="W/m"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="thermal.advected_heat" valueReference="46" description="Heat carried in by the flow in the last internal step, -integral of rho c v.grad T" causality="output" variability="continuous" initial="calculated">
      <Real unit="W/m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="thermal.balance_residual" valueReference="47" description="Relative residual of the last internal step&apos;s heat balance (dH against dt times the wall and advected heat)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="ring.wall_min" valueReference="48" description="Thinnest wall round the ring bifilm (shape ring; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="ring.wall_max" valueReference="49" description="Thickest wall round the ring bifilm (shape ring; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="ring.inner_area" valueReference="50" description="Area the ring&apos;s wall encloses (shape ring; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="ring.inner_area_change" valueReference="51" description="Relative change of the enclosed area since the start: the bifilm&apos;s opening (&gt; 0) (shape ring; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="fluid.reynolds_height" valueReference="52" description="Reynolds number of the liquid on the domain height, rho_f |v|max H / mu" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="farfield.u[1,1]" valueReference="20000" description="Far-field fluid velocity, x component, at grid point (1, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="farfield.u[2,1]" valueReference="20001" description="Far-field fluid velocity, x component, at grid point (2, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="farfield.u[3,1]" valueReference="20002" description="Far-field fluid velocity, x component, at grid point (3, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="farfield.u[4,1]" valueReference="20003" description="Far-field fluid velocity, x component, at grid point (4, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="farfield.u[5,1]" valueReference="20004" description="Far-field fluid velocity, x component, at grid point (5, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="farfield.u[6,1]" valueReference="20005" description="Far-field fluid velocity, x component, at grid point (6, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="farfield.u[7,1]" valueReference="20006" description="Far-field fluid velocity, x component, at grid point (7, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="farfield.u[8,1]" valueReference="20007" description="Far-field fluid velocity, x component, at grid point (8, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="farfield.u[9,1]" valueReference="20008" description="Far-field fluid velocity, x component, at grid point (9, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="farfield.u[10,1]" valueReference="20009" description="Far-field fluid velocity, x component, at grid point (10, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="farfield.u[11,1]" valueReference="20010" description="Far-field fluid velocity, x component, at grid point (11, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="farfield.u[1,2]" valueReference="20011" description="Far-field fluid velocity, x component, at grid point (1, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="farfield.u[2,2]" valueReference="20012" description="Far-field fluid velocity, x component, at grid point (2, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="farfield.u[3,2]" valueReference="20013" description="Far-field fluid velocity, x component, at grid point (3, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="farfield.u[4,2]" valueReference="20014" description="Far-field fluid velocity, x component, at grid point (4, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="farfield.u[5,2]" valueReference="20015" description="Far-field fluid velocity, x component, at grid point (5, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="farfield.u[6,2]" valueReference="20016" description="Far-field fluid velocity, x component, at grid point (6, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="farfield.u[7,2]" valueReference="20017" description="Far-field fluid velocity, x component, at grid point (7, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="farfield.u[8,2]" valueReference="20018" description="Far-field fluid velocity, x component, at grid point (8, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="farfield.u[9,2]" valueReference="20019" description="Far-field fluid velocity, x component, at grid point (9, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="farfield.u[10,2]" valueReference="20020" description="Far-field fluid velocity, x component, at grid point (10, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="farfield.u[11,2]" valueReference="20021" description="Far-field fluid velocity, x component, at grid point (11, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="farfield.u[1,3]" valueReference="20022" description="Far-field fluid velocity, x component, at grid point (1, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="farfield.u[2,3]" valueReference="20023" description="Far-field fluid velocity, x component, at grid point (2, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="farfield.u[3,3]" valueReference="20024" description="Far-field fluid velocity, x component, at grid point (3, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="farfield.u[4,3]" valueReference="20025" description="Far-field fluid velocity, x component, at grid point (4, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="farfield.u[5,3]" valueReference="20026" description="Far-field fluid velocity, x component, at grid point (5, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="farfield.u[6,3]" valueReference="20027" description="Far-field fluid velocity, x component, at grid point (6, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="farfield.u[7,3]" valueReference="20028" description="Far-field fluid velocity, x component, at grid point (7, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="farfield.u[8,3]" valueReference="20029" description="Far-field fluid velocity, x component, at grid point (8, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="farfield.u[9,3]" valueReference="20030" description="Far-field fluid velocity, x component, at grid point (9, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="farfield.u[10,3]" valueReference="20031" description="Far-field fluid velocity, x component, at grid point (10, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="farfield.u[11,3]" valueReference="20032" description="Far-field fluid velocity, x component, at grid point (11, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="farfield.u[1,4]" valueReference="20033" description="Far-field fluid velocity, x component, at grid point (1, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="farfield.u[2,4]" valueReference="20034" description="Far-field fluid velocity, x component, at grid point (2, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="farfield.u[3,4]" valueReference="20035" description="Far-field fluid velocity, x component, at grid point (3, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="farfield.u[4,4]" valueReference="20036" description="Far-field fluid velocity, x component, at grid point (4, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="farfield.u[5,4]" valueReference="20037" description="Far-field fluid velocity, x component, at grid point (5, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="farfield.u[6,4]" valueReference="20038" description="Far-field fluid velocity, x component, at grid point (6, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="farfield.u[7,4]" valueReference="20039" description="Far-field fluid velocity, x component, at grid point (7, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="farfield.u[8,4]" valueReference="20040" description="Far-field fluid velocity, x component, at grid point (8, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="farfield.u[9,4]" valueReference="20041" description="Far-field fluid velocity, x component, at grid point (9, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="farfield.u[10,4]" valueReference="20042" description="Far-field fluid velocity, x component, at grid point (10, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="farfield.u[11,4]" valueReference="20043" description="Far-field fluid velocity, x component, at grid point (11, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="farfield.u[1,5]" valueReference="20044" description="Far-field fluid velocity, x component, at grid point (1, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="farfield.u[2,5]" valueReference="20045" description="Far-field fluid velocity, x component, at grid point (2, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="farfield.u[3,5]" valueReference="20046" description="Far-field fluid velocity, x component, at grid point (3, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="farfield.u[4,5]" valueReference="20047" description="Far-field fluid velocity, x component, at grid point (4, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="farfield.u[5,5]" valueReference="20048" description="Far-field fluid velocity, x component, at grid point (5, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="farfield.u[6,5]" valueReference="20049" description="Far-field fluid velocity, x component, at grid point (6, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="farfield.u[7,5]" valueReference="20050" description="Far-field fluid velocity, x component, at grid point (7, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="farfield.u[8,5]" valueReference="20051" description="Far-field fluid velocity, x component, at grid point (8, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="farfield.u[9,5]" valueReference="20052" description="Far-field fluid velocity, x component, at grid point (9, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="farfield.u[10,5]" valueReference="20053" description="Far-field fluid velocity, x component, at grid point (10, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="farfield.u[11,5]" valueReference="20054" description="Far-field fluid velocity, x component, at grid point (11, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="farfield.u[1,6]" valueReference="20055" description="Far-field fluid velocity, x component, at grid point (1, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="farfield.u[2,6]" valueReference="20056" description="Far-field fluid velocity, x component, at grid point (2, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="farfield.u[3,6]" valueReference="20057" description="Far-field fluid velocity, x component, at grid point (3, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="farfield.u[4,6]" valueReference="20058" description="Far-field fluid velocity, x component, at grid point (4, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="farfield.u[5,6]" valueReference="20059" description="Far-field fluid velocity, x component, at grid point (5, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="farfield.u[6,6]" valueReference="20060" description="Far-field fluid velocity, x component, at grid point (6, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="farfield.u[7,6]" valueReference="20061" description="Far-field fluid velocity, x component, at grid point (7, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="farfield.u[8,6]" valueReference="20062" description="Far-field fluid velocity, x component, at grid point (8, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="farfield.u[9,6]" valueReference="20063" description="Far-field fluid velocity, x component, at grid point (9, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="farfield.u[10,6]" valueReference="20064" description="Far-field fluid velocity, x component, at grid point (10, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="farfield.u[11,6]" valueReference="20065" description="Far-field fluid velocity, x component, at grid point (11, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="farfield.u[1,7]" valueReference="20066" description="Far-field fluid velocity, x component, at grid point (1, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="farfield.u[2,7]" valueReference="20067" description="Far-field fluid velocity, x component, at grid point (2, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="farfield.u[3,7]" valueReference="20068" description="Far-field fluid velocity, x component, at grid point (3, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="farfield.u[4,7]" valueReference="20069" description="Far-field fluid velocity, x component, at grid point (4, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="farfield.u[5,7]" valueReference="20070" description="Far-field fluid velocity, x component, at grid point (5, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="farfield.u[6,7]" valueReference="20071" description="Far-field fluid velocity, x component, at grid point (6, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="farfield.u[7,7]" valueReference="20072" description="Far-field fluid velocity, x component, at grid point (7, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="farfield.u[8,7]" valueReference="20073" description="Far-field fluid velocity, x component, at grid point (8, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="farfield.u[9,7]" valueReference="20074" description="Far-field fluid velocity, x component, at grid point (9, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="farfield.u[10,7]" valueReference="20075" description="Far-field fluid velocity, x component, at grid point (10, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="farfield.u[11,7]" valueReference="20076" description="Far-field fluid velocity, x component, at grid point (11, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="farfield.u[1,8]" valueReference="20077" description="Far-field fluid velocity, x component, at grid point (1, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="farfield.u[2,8]" valueReference="20078" description="Far-field fluid velocity, x component, at grid point (2, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="farfield.u[3,8]" valueReference="20079" description="Far-field fluid velocity, x component, at grid point (3, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="farfield.u[4,8]" valueReference="20080" description="Far-field fluid velocity, x component, at grid point (4, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="farfield.u[5,8]" valueReference="20081" description="Far-field fluid velocity, x component, at grid point (5, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="farfield.u[6,8]" valueReference="20082" description="Far-field fluid velocity, x component, at grid point (6, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="farfield.u[7,8]" valueReference="20083" description="Far-field fluid velocity, x component, at grid point (7, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="farfield.u[8,8]" valueReference="20084" description="Far-field fluid velocity, x component, at grid point (8, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="farfield.u[9,8]" valueReference="20085" description="Far-field fluid velocity, x component, at grid point (9, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="farfield.u[10,8]" valueReference="20086" description="Far-field fluid velocity, x component, at grid point (10, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="farfield.u[11,8]" valueReference="20087" description="Far-field fluid velocity, x component, at grid point (11, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="farfield.u[1,9]" valueReference="20088" description="Far-field fluid velocity, x component, at grid point (1, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="farfield.u[2,9]" valueReference="20089" description="Far-field fluid velocity, x component, at grid point (2, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="farfield.u[3,9]" valueReference="20090" description="Far-field fluid velocity, x component, at grid point (3, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="farfield.u[4,9]" valueReference="20091" description="Far-field fluid velocity, x component, at grid point (4, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="farfield.u[5,9]" valueReference="20092" description="Far-field fluid velocity, x component, at grid point (5, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="farfield.u[6,9]" valueReference="20093" description="Far-field fluid velocity, x component, at grid point (6, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="farfield.u[7,9]" valueReference="20094" description="Far-field fluid velocity, x component, at grid point (7, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="farfield.u[8,9]" valueReference="20095" description="Far-field fluid velocity, x component, at grid point (8, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="farfield.u[9,9]" valueReference="20096" description="Far-field fluid velocity, x component, at grid point (9, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="farfield.u[10,9]" valueReference="20097" description="Far-field fluid velocity, x component, at grid point (10, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="farfield.u[11,9]" valueReference="20098" description="Far-field fluid velocity, x component, at grid point (11, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="farfield.u[1,10]" valueReference="20099" description="Far-field fluid velocity, x component, at grid point (1, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="farfield.u[2,10]" valueReference="20100" description="Far-field fluid velocity, x component, at grid point (2, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="farfield.u[3,10]" valueReference="20101" description="Far-field fluid velocity, x component, at grid point (3, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="farfield.u[4,10]" valueReference="20102" description="Far-field fluid velocity, x component, at grid point (4, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="farfield.u[5,10]" valueReference="20103" description="Far-field fluid velocity, x component, at grid point (5, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="farfield.u[6,10]" valueReference="20104" description="Far-field fluid velocity, x component, at grid point (6, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="farfield.u[7,10]" valueReference="20105" description="Far-field fluid velocity, x component, at grid point (7, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="farfield.u[8,10]" valueReference="20106" description="Far-field fluid velocity, x component, at grid point (8, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="farfield.u[9,10]" valueReference="20107" description="Far-field fluid velocity, x component, at grid point (9, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="farfield.u[10,10]" valueReference="20108" description="Far-field fluid velocity, x component, at grid point (10, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="farfield.u[11,10]" valueReference="20109" description="Far-field fluid velocity, x component, at grid point (11, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="farfield.u[1,11]" valueReference="20110" description="Far-field fluid velocity, x component, at grid point (1, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="farfield.u[2,11]" valueReference="20111" description="Far-field fluid velocity, x component, at grid point (2, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="farfield.u[3,11]" valueReference="20112" description="Far-field fluid velocity, x component, at grid point (3, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="farfield.u[4,11]" valueReference="20113" description="Far-field fluid velocity, x component, at grid point (4, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="farfield.u[5,11]" valueReference="20114" description="Far-field fluid velocity, x component, at grid point (5, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="farfield.u[6,11]" valueReference="20115" description="Far-field fluid velocity, x component, at grid point (6, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="farfield.u[7,11]" valueReference="20116" description="Far-field fluid velocity, x component, at grid point (7, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="farfield.u[8,11]" valueReference="20117" description="Far-field fluid velocity, x component, at grid point (8, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="farfield.u[9,11]" valueReference="20118" description="Far-field fluid velocity, x component, at grid point (9, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="farfield.u[10,11]" valueReference="20119" description="Far-field fluid velocity, x component, at grid point (10, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="farfield.u[11,11]" valueReference="20120" description="Far-field fluid velocity, x component, at grid point (11, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="farfield.u[1,12]" valueReference="20121" description="Far-field fluid velocity, x component, at grid point (1, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="farfield.u[2,12]" valueReference="20122" description="Far-field fluid velocity, x component, at grid point (2, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="farfield.u[3,12]" valueReference="20123" description="Far-field fluid velocity, x component, at grid point (3, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="farfield.u[4,12]" valueReference="20124" description="Far-field fluid velocity, x component, at grid point (4, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="farfield.u[5,12]" valueReference="20125" description="Far-field fluid velocity, x component, at grid point (5, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="farfield.u[6,12]" valueReference="20126" description="Far-field fluid velocity, x component, at grid point (6, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="farfield.u[7,12]" valueReference="20127" description="Far-field fluid velocity, x component, at grid point (7, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="farfield.u[8,12]" valueReference="20128" description="Far-field fluid velocity, x component, at grid point (8, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="farfield.u[9,12]" valueReference="20129" description="Far-field fluid velocity, x component, at grid point (9, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="farfield.u[10,12]" valueReference="20130" description="Far-field fluid velocity, x component, at grid point (10, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="farfield.u[11,12]" valueReference="20131" description="Far-field fluid velocity, x component, at grid point (11, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="farfield.u[1,13]" valueReference="20132" description="Far-field fluid velocity, x component, at grid point (1, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="farfield.u[2,13]" valueReference="20133" description="Far-field fluid velocity, x component, at grid point (2, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="farfield.u[3,13]" valueReference="20134" description="Far-field fluid velocity, x component, at grid point (3, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="farfield.u[4,13]" valueReference="20135" description="Far-field fluid velocity, x component, at grid point (4, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="farfield.u[5,13]" valueReference="20136" description="Far-field fluid velocity, x component, at grid point (5, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="farfield.u[6,13]" valueReference="20137" description="Far-field fluid velocity, x component, at grid point (6, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="farfield.u[7,13]" valueReference="20138" description="Far-field fluid velocity, x component, at grid point (7, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="farfield.u[8,13]" valueReference="20139" description="Far-field fluid velocity, x component, at grid point (8, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="farfield.u[9,13]" valueReference="20140" description="Far-field fluid velocity, x component, at grid point (9, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="farfield.u[10,13]" valueReference="20141" description="Far-field fluid velocity, x component, at grid point (10, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="farfield.u[11,13]" valueReference="20142" description="Far-field fluid velocity, x component, at grid point (11, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="farfield.u[1,14]" valueReference="20143" description="Far-field fluid velocity, x component, at grid point (1, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="farfield.u[2,14]" valueReference="20144" description="Far-field fluid velocity, x component, at grid point (2, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="farfield.u[3,14]" valueReference="20145" description="Far-field fluid velocity, x component, at grid point (3, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="farfield.u[4,14]" valueReference="20146" description="Far-field fluid velocity, x component, at grid point (4, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="farfield.u[5,14]" valueReference="20147" description="Far-field fluid velocity, x component, at grid point (5, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="farfield.u[6,14]" valueReference="20148" description="Far-field fluid velocity, x component, at grid point (6, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="farfield.u[7,14]" valueReference="20149" description="Far-field fluid velocity, x component, at grid point (7, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="farfield.u[8,14]" valueReference="20150" description="Far-field fluid velocity, x component, at grid point (8, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="farfield.u[9,14]" valueReference="20151" description="Far-field fluid velocity, x component, at grid point (9, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="farfield.u[10,14]" valueReference="20152" description="Far-field fluid velocity, x component, at grid point (10, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="farfield.u[11,14]" valueReference="20153" description="Far-field fluid velocity, x component, at grid point (11, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="farfield.u[1,15]" valueReference="20154" description="Far-field fluid velocity, x component, at grid point (1, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="farfield.u[2,15]" valueReference="20155" description="Far-field fluid velocity, x component, at grid point (2, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="farfield.u[3,15]" valueReference="20156" description="Far-field fluid velocity, x component, at grid point (3, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="farfield.u[4,15]" valueReference="20157" description="Far-field fluid velocity, x component, at grid point (4, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="farfield.u[5,15]" valueReference="20158" description="Far-field fluid velocity, x component, at grid point (5, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="farfield.u[6,15]" valueReference="20159" description="Far-field fluid velocity, x component, at grid point (6, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="farfield.u[7,15]" valueReference="20160" description="Far-field fluid velocity, x component, at grid point (7, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="farfield.u[8,15]" valueReference="20161" description="Far-field fluid velocity, x component, at grid point (8, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="farfield.u[9,15]" valueReference="20162" description="Far-field fluid velocity, x component, at grid point (9, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="farfield.u[10,15]" valueReference="20163" description="Far-field fluid velocity, x component, at grid point (10, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="farfield.u[11,15]" valueReference="20164" description="Far-field fluid velocity, x component, at grid point (11, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="farfield.u[1,16]" valueReference="20165" description="Far-field fluid velocity, x component, at grid point (1, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="farfield.u[2,16]" valueReference="20166" description="Far-field fluid velocity, x component, at grid point (2, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="farfield.u[3,16]" valueReference="20167" description="Far-field fluid velocity, x component, at grid point (3, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="farfield.u[4,16]" valueReference="20168" description="Far-field fluid velocity, x component, at grid point (4, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="farfield.u[5,16]" valueReference="20169" description="Far-field fluid velocity, x component, at grid point (5, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="farfield.u[6,16]" valueReference="20170" description="Far-field fluid velocity, x component, at grid point (6, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="farfield.u[7,16]" valueReference="20171" description="Far-field fluid velocity, x component, at grid point (7, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="farfield.u[8,16]" valueReference="20172" description="Far-field fluid velocity, x component, at grid point (8, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="farfield.u[9,16]" valueReference="20173" description="Far-field fluid velocity, x component, at grid point (9, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="farfield.u[10,16]" valueReference="20174" description="Far-field fluid velocity, x component, at grid point (10, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="farfield.u[11,16]" valueReference="20175" description="Far-field fluid velocity, x component, at grid point (11, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="farfield.u[1,17]" valueReference="20176" description="Far-field fluid velocity, x component, at grid point (1, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="farfield.u[2,17]" valueReference="20177" description="Far-field fluid velocity, x component, at grid point (2, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="farfield.u[3,17]" valueReference="20178" description="Far-field fluid velocity, x component, at grid point (3, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="farfield.u[4,17]" valueReference="20179" description="Far-field fluid velocity, x component, at grid point (4, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="farfield.u[5,17]" valueReference="20180" description="Far-field fluid velocity, x component, at grid point (5, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="farfield.u[6,17]" valueReference="20181" description="Far-field fluid velocity, x component, at grid point (6, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="farfield.u[7,17]" valueReference="20182" description="Far-field fluid velocity, x component, at grid point (7, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="farfield.u[8,17]" valueReference="20183" description="Far-field fluid velocity, x component, at grid point (8, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="farfield.u[9,17]" valueReference="20184" description="Far-field fluid velocity, x component, at grid point (9, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="farfield.u[10,17]" valueReference="20185" description="Far-field fluid velocity, x component, at grid point (10, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="farfield.u[11,17]" valueReference="20186" description="Far-field fluid velocity, x component, at grid point (11, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="farfield.u[1,18]" valueReference="20187" description="Far-field fluid velocity, x component, at grid point (1, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="farfield.u[2,18]" valueReference="20188" description="Far-field fluid velocity, x component, at grid point (2, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="farfield.u[3,18]" valueReference="20189" description="Far-field fluid velocity, x component, at grid point (3, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="farfield.u[4,18]" valueReference="20190" description="Far-field fluid velocity, x component, at grid point (4, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="farfield.u[5,18]" valueReference="20191" description="Far-field fluid velocity, x component, at grid point (5, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="farfield.u[6,18]" valueReference="20192" description="Far-field fluid velocity, x component, at grid point (6, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="farfield.u[7,18]" valueReference="20193" description="Far-field fluid velocity, x component, at grid point (7, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="farfield.u[8,18]" valueReference="20194" description="Far-field fluid velocity, x component, at grid point (8, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="farfield.u[9,18]" valueReference="20195" description="Far-field fluid velocity, x component, at grid point (9, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="farfield.u[10,18]" valueReference="20196" description="Far-field fluid velocity, x component, at grid point (10, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="farfield.u[11,18]" valueReference="20197" description="Far-field fluid velocity, x component, at grid point (11, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="farfield.u[1,19]" valueReference="20198" description="Far-field fluid velocity, x component, at grid point (1, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="farfield.u[2,19]" valueReference="20199" description="Far-field fluid velocity, x component, at grid point (2, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="farfield.u[3,19]" valueReference="20200" description="Far-field fluid velocity, x component, at grid point (3, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="farfield.u[4,19]" valueReference="20201" description="Far-field fluid velocity, x component, at grid point (4, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="farfield.u[5,19]" valueReference="20202" description="Far-field fluid velocity, x component, at grid point (5, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="farfield.u[6,19]" valueReference="20203" description="Far-field fluid velocity, x component, at grid point (6, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="farfield.u[7,19]" valueReference="20204" description="Far-field fluid velocity, x component, at grid point (7, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="farfield.u[8,19]" valueReference="20205" description="Far-field fluid velocity, x component, at grid point (8, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="farfield.u[9,19]" valueReference="20206" description="Far-field fluid velocity, x component, at grid point (9, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="farfield.u[10,19]" valueReference="20207" description="Far-field fluid velocity, x component, at grid point (10, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="farfield.u[11,19]" valueReference="20208" description="Far-field fluid velocity, x component, at grid point (11, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="farfield.u[1,20]" valueReference="20209" description="Far-field fluid velocity, x component, at grid point (1, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="farfield.u[2,20]" valueReference="20210" description="Far-field fluid velocity, x component, at grid point (2, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="farfield.u[3,20]" valueReference="20211" description="Far-field fluid velocity, x component, at grid point (3, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="farfield.u[4,20]" valueReference="20212" description="Far-field fluid velocity, x component, at grid point (4, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="farfield.u[5,20]" valueReference="20213" description="Far-field fluid velocity, x component, at grid point (5, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="farfield.u[6,20]" valueReference="20214" description="Far-field fluid velocity, x component, at grid point (6, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="farfield.u[7,20]" valueReference="20215" description="Far-field fluid velocity, x component, at grid point (7, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="farfield.u[8,20]" valueReference="20216" description="Far-field fluid velocity, x component, at grid point (8, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="farfield.u[9,20]" valueReference="20217" description="Far-field fluid velocity, x component, at grid point (9, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="farfield.u[10,20]" valueReference="20218" description="Far-field fluid velocity, x component, at grid point (10, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="farfield.u[11,20]" valueReference="20219" description="Far-field fluid velocity, x component, at grid point (11, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="farfield.u[1,21]" valueReference="20220" description="Far-field fluid velocity, x component, at grid point (1, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="farfield.u[2,21]" valueReference="20221" description="Far-field fluid velocity, x component, at grid point (2, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="farfield.u[3,21]" valueReference="20222" description="Far-field fluid velocity, x component, at grid point (3, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="farfield.u[4,21]" valueReference="20223" description="Far-field fluid velocity, x component, at grid point (4, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="farfield.u[5,21]" valueReference="20224" description="Far-field fluid velocity, x component, at grid point (5, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="farfield.u[6,21]" valueReference="20225" description="Far-field fluid velocity, x component, at grid point (6, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="farfield.u[7,21]" valueReference="20226" description="Far-field fluid velocity, x component, at grid point (7, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="farfield.u[8,21]" valueReference="20227" description="Far-field fluid velocity, x component, at grid point (8, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="farfield.u[9,21]" valueReference="20228" description="Far-field fluid velocity, x component, at grid point (9, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="farfield.u[10,21]" valueReference="20229" description="Far-field fluid velocity, x component, at grid point (10, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="farfield.u[11,21]" valueReference="20230" description="Far-field fluid velocity, x component, at grid point (11, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="farfield.v[1,1]" valueReference="30000" description="Far-field fluid velocity, y component, at grid point (1, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="farfield.v[2,1]" valueReference="30001" description="Far-field fluid velocity, y component, at grid point (2, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="farfield.v[3,1]" valueReference="30002" description="Far-field fluid velocity, y component, at grid point (3, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="farfield.v[4,1]" valueReference="30003" description="Far-field fluid velocity, y component, at grid point (4, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="farfield.v[5,1]" valueReference="30004" description="Far-field fluid velocity, y component, at grid point (5, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="farfield.v[6,1]" valueReference="30005" description="Far-field fluid velocity, y component, at grid point (6, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="farfield.v[7,1]" valueReference="30006" description="Far-field fluid velocity, y component, at grid point (7, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="farfield.v[8,1]" valueReference="30007" description="Far-field fluid velocity, y component, at grid point (8, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="farfield.v[9,1]" valueReference="30008" description="Far-field fluid velocity, y component, at grid point (9, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="farfield.v[10,1]" valueReference="30009" description="Far-field fluid velocity, y component, at grid point (10, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="farfield.v[11,1]" valueReference="30010" description="Far-field fluid velocity, y component, at grid point (11, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="farfield.v[1,2]" valueReference="30011" description="Far-field fluid velocity, y component, at grid point (1, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="farfield.v[2,2]" valueReference="30012" description="Far-field fluid velocity, y component, at grid point (2, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="farfield.v[3,2]" valueReference="30013" description="Far-field fluid velocity, y component, at grid point (3, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="farfield.v[4,2]" valueReference="30014" description="Far-field fluid velocity, y component, at grid point (4, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="farfield.v[5,2]" valueReference="30015" description="Far-field fluid velocity, y component, at grid point (5, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="farfield.v[6,2]" valueReference="30016" description="Far-field fluid velocity, y component, at grid point (6, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="farfield.v[7,2]" valueReference="30017" description="Far-field fluid velocity, y component, at grid point (7, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="farfield.v[8,2]" valueReference="30018" description="Far-field fluid velocity, y component, at grid point (8, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="farfield.v[9,2]" valueReference="30019" description="Far-field fluid velocity, y component, at grid point (9, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="farfield.v[10,2]" valueReference="30020" description="Far-field fluid velocity, y component, at grid point (10, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="farfield.v[11,2]" valueReference="30021" description="Far-field fluid velocity, y component, at grid point (11, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="farfield.v[1,3]" valueReference="30022" description="Far-field fluid velocity, y component, at grid point (1, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="farfield.v[2,3]" valueReference="30023" description="Far-field fluid velocity, y component, at grid point (2, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="farfield.v[3,3]" valueReference="30024" description="Far-field fluid velocity, y component, at grid point (3, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="farfield.v[4,3]" valueReference="30025" description="Far-field fluid velocity, y component, at grid point (4, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="farfield.v[5,3]" valueReference="30026" description="Far-field fluid velocity, y component, at grid point (5, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="farfield.v[6,3]" valueReference="30027" description="Far-field fluid velocity, y component, at grid point (6, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="farfield.v[7,3]" valueReference="30028" description="Far-field fluid velocity, y component, at grid point (7, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="farfield.v[8,3]" valueReference="30029" description="Far-field fluid velocity, y component, at grid point (8, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="farfield.v[9,3]" valueReference="30030" description="Far-field fluid velocity, y component, at grid point (9, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="farfield.v[10,3]" valueReference="30031" description="Far-field fluid velocity, y component, at grid point (10, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="farfield.v[11,3]" valueReference="30032" description="Far-field fluid velocity, y component, at grid point (11, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="farfield.v[1,4]" valueReference="30033" description="Far-field fluid velocity, y component, at grid point (1, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="farfield.v[2,4]" valueReference="30034" description="Far-field fluid velocity, y component, at grid point (2, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="farfield.v[3,4]" valueReference="30035" description="Far-field fluid velocity, y component, at grid point (3, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="farfield.v[4,4]" valueReference="30036" description="Far-field fluid velocity, y component, at grid point (4, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="farfield.v[5,4]" valueReference="30037" description="Far-field fluid velocity, y component, at grid point (5, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="farfield.v[6,4]" valueReference="30038" description="Far-field fluid velocity, y component, at grid point (6, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="farfield.v[7,4]" valueReference="30039" description="Far-field fluid velocity, y component, at grid point (7, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="farfield.v[8,4]" valueReference="30040" description="Far-field fluid velocity, y component, at grid point (8, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="farfield.v[9,4]" valueReference="30041" description="Far-field fluid velocity, y component, at grid point (9, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="farfield.v[10,4]" valueReference="30042" description="Far-field fluid velocity, y component, at grid point (10, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="farfield.v[11,4]" valueReference="30043" description="Far-field fluid velocity, y component, at grid point (11, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="farfield.v[1,5]" valueReference="30044" description="Far-field fluid velocity, y component, at grid point (1, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="farfield.v[2,5]" valueReference="30045" description="Far-field fluid velocity, y component, at grid point (2, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="farfield.v[3,5]" valueReference="30046" description="Far-field fluid velocity, y component, at grid point (3, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="farfield.v[4,5]" valueReference="30047" description="Far-field fluid velocity, y component, at grid point (4, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="farfield.v[5,5]" valueReference="30048" description="Far-field fluid velocity, y component, at grid point (5, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="farfield.v[6,5]" valueReference="30049" description="Far-field fluid velocity, y component, at grid point (6, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="farfield.v[7,5]" valueReference="30050" description="Far-field fluid velocity, y component, at grid point (7, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="farfield.v[8,5]" valueReference="30051" description="Far-field fluid velocity, y component, at grid point (8, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="farfield.v[9,5]" valueReference="30052" description="Far-field fluid velocity, y component, at grid point (9, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="farfield.v[10,5]" valueReference="30053" description="Far-field fluid velocity, y component, at grid point (10, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="farfield.v[11,5]" valueReference="30054" description="Far-field fluid velocity, y component, at grid point (11, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="farfield.v[1,6]" valueReference="30055" description="Far-field fluid velocity, y component, at grid point (1, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="farfield.v[2,6]" valueReference="30056" description="Far-field fluid velocity, y component, at grid point (2, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="farfield.v[3,6]" valueReference="30057" description="Far-field fluid velocity, y component, at grid point (3, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="farfield.v[4,6]" valueReference="30058" description="Far-field fluid velocity, y component, at grid point (4, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="farfield.v[5,6]" valueReference="30059" description="Far-field fluid velocity, y component, at grid point (5, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="farfield.v[6,6]" valueReference="30060" description="Far-field fluid velocity, y component, at grid point (6, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="farfield.v[7,6]" valueReference="30061" description="Far-field fluid velocity, y component, at grid point (7, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="farfield.v[8,6]" valueReference="30062" description="Far-field fluid velocity, y component, at grid point (8, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="farfield.v[9,6]" valueReference="30063" description="Far-field fluid velocity, y component, at grid point (9, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="farfield.v[10,6]" valueReference="30064" description="Far-field fluid velocity, y component, at grid point (10, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="farfield.v[11,6]" valueReference="30065" description="Far-field fluid velocity, y component, at grid point (11, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="farfield.v[1,7]" valueReference="30066" description="Far-field fluid velocity, y component, at grid point (1, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="farfield.v[2,7]" valueReference="30067" description="Far-field fluid velocity, y component, at grid point (2, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="farfield.v[3,7]" valueReference="30068" description="Far-field fluid velocity, y component, at grid point (3, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="farfield.v[4,7]" valueReference="30069" description="Far-field fluid velocity, y component, at grid point (4, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="farfield.v[5,7]" valueReference="30070" description="Far-field fluid velocity, y component, at grid point (5, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="farfield.v[6,7]" valueReference="30071" description="Far-field fluid velocity, y component, at grid point (6, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="farfield.v[7,7]" valueReference="30072" description="Far-field fluid velocity, y component, at grid point (7, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="farfield.v[8,7]" valueReference="30073" description="Far-field fluid velocity, y component, at grid point (8, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="farfield.v[9,7]" valueReference="30074" description="Far-field fluid velocity, y component, at grid point (9, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="farfield.v[10,7]" valueReference="30075" description="Far-field fluid velocity, y component, at grid point (10, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="farfield.v[11,7]" valueReference="30076" description="Far-field fluid velocity, y component, at grid point (11, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="farfield.v[1,8]" valueReference="30077" description="Far-field fluid velocity, y component, at grid point (1, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="farfield.v[2,8]" valueReference="30078" description="Far-field fluid velocity, y component, at grid point (2, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="farfield.v[3,8]" valueReference="30079" description="Far-field fluid velocity, y component, at grid point (3, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="farfield.v[4,8]" valueReference="30080" description="Far-field fluid velocity, y component, at grid point (4, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="farfield.v[5,8]" valueReference="30081" description="Far-field fluid velocity, y component, at grid point (5, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="farfield.v[6,8]" valueReference="30082" description="Far-field fluid velocity, y component, at grid point (6, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="farfield.v[7,8]" valueReference="30083" description="Far-field fluid velocity, y component, at grid point (7, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="farfield.v[8,8]" valueReference="30084" description="Far-field fluid velocity, y component, at grid point (8, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="farfield.v[9,8]" valueReference="30085" description="Far-field fluid velocity, y component, at grid point (9, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="farfield.v[10,8]" valueReference="30086" description="Far-field fluid velocity, y component, at grid point (10, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="farfield.v[11,8]" valueReference="30087" description="Far-field fluid velocity, y component, at grid point (11, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="farfield.v[1,9]" valueReference="30088" description="Far-field fluid velocity, y component, at grid point (1, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="farfield.v[2,9]" valueReference="30089" description="Far-field fluid velocity, y component, at grid point (2, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="farfield.v[3,9]" valueReference="30090" description="Far-field fluid velocity, y component, at grid point (3, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="farfield.v[4,9]" valueReference="30091" description="Far-field fluid velocity, y component, at grid point (4, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="farfield.v[5,9]" valueReference="30092" description="Far-field fluid velocity, y component, at grid point (5, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="farfield.v[6,9]" valueReference="30093" description="Far-field fluid velocity, y component, at grid point (6, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="farfield.v[7,9]" valueReference="30094" description="Far-field fluid velocity, y component, at grid point (7, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="farfield.v[8,9]" valueReference="30095" description="Far-field fluid velocity, y component, at grid point (8, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="farfield.v[9,9]" valueReference="30096" description="Far-field fluid velocity, y component, at grid point (9, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="farfield.v[10,9]" valueReference="30097" description="Far-field fluid velocity, y component, at grid point (10, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="farfield.v[11,9]" valueReference="30098" description="Far-field fluid velocity, y component, at grid point (11, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="farfield.v[1,10]" valueReference="30099" description="Far-field fluid velocity, y component, at grid point (1, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="farfield.v[2,10]" valueReference="30100" description="Far-field fluid velocity, y component, at grid point (2, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="farfield.v[3,10]" valueReference="30101" description="Far-field fluid velocity, y component, at grid point (3, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="farfield.v[4,10]" valueReference="30102" description="Far-field fluid velocity, y component, at grid point (4, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="farfield.v[5,10]" valueReference="30103" description="Far-field fluid velocity, y component, at grid point (5, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="farfield.v[6,10]" valueReference="30104" description="Far-field fluid velocity, y component, at grid point (6, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="farfield.v[7,10]" valueReference="30105" description="Far-field fluid velocity, y component, at grid point (7, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="farfield.v[8,10]" valueReference="30106" description="Far-field fluid velocity, y component, at grid point (8, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="farfield.v[9,10]" valueReference="30107" description="Far-field fluid velocity, y component, at grid point (9, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="farfield.v[10,10]" valueReference="30108" description="Far-field fluid velocity, y component, at grid point (10, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="farfield.v[11,10]" valueReference="30109" description="Far-field fluid velocity, y component, at grid point (11, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 452 -->
    <ScalarVariable name="farfield.v[1,11]" valueReference="30110" description="Far-field fluid velocity, y component, at grid point (1, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 453 -->
    <ScalarVariable name="farfield.v[2,11]" valueReference="30111" description="Far-field fluid velocity, y component, at grid point (2, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 454 -->
    <ScalarVariable name="farfield.v[3,11]" valueReference="30112" description="Far-field fluid velocity, y component, at grid point (3, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 455 -->
    <ScalarVariable name="farfield.v[4,11]" valueReference="30113" description="Far-field fluid velocity, y component, at grid point (4, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 456 -->
    <ScalarVariable name="farfield.v[5,11]" valueReference="30114" description="Far-field fluid velocity, y component, at grid point (5, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 457 -->
    <ScalarVariable name="farfield.v[6,11]" valueReference="30115" description="Far-field fluid velocity, y component, at grid point (6, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 458 -->
    <ScalarVariable name="farfield.v[7,11]" valueReference="30116" description="Far-field fluid velocity, y component, at grid point (7, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 459 -->
    <ScalarVariable name="farfield.v[8,11]" valueReference="30117" description="Far-field fluid velocity, y component, at grid point (8, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 460 -->
    <ScalarVariable name="farfield.v[9,11]" valueReference="30118" description="Far-field fluid velocity, y component, at grid point (9, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 461 -->
    <ScalarVariable name="farfield.v[10,11]" valueReference="30119" description="Far-field fluid velocity, y component, at grid point (10, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 462 -->
    <ScalarVariable name="farfield.v[11,11]" valueReference="30120" description="Far-field fluid velocity, y component, at grid point (11, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 463 -->
    <ScalarVariable name="farfield.v[1,12]" valueReference="30121" description="Far-field fluid velocity, y component, at grid point (1, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 464 -->
    <ScalarVariable name="farfield.v[2,12]" valueReference="30122" description="Far-field fluid velocity, y component, at grid point (2, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 465 -->
    <ScalarVariable name="farfield.v[3,12]" valueReference="30123" description="Far-field fluid velocity, y component, at grid point (3, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 466 -->
    <ScalarVariable name="farfield.v[4,12]" valueReference="30124" description="Far-field fluid velocity, y component, at grid point (4, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 467 -->
    <ScalarVariable name="farfield.v[5,12]" valueReference="30125" description="Far-field fluid velocity, y component, at grid point (5, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 468 -->
    <ScalarVariable name="farfield.v[6,12]" valueReference="30126" description="Far-field fluid velocity, y component, at grid point (6, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 469 -->
    <ScalarVariable name="farfield.v[7,12]" valueReference="30127" description="Far-field fluid velocity, y component, at grid point (7, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 470 -->
    <ScalarVariable name="farfield.v[8,12]" valueReference="30128" description="Far-field fluid velocity, y component, at grid point (8, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 471 -->
    <ScalarVariable name="farfield.v[9,12]" valueReference="30129" description="Far-field fluid velocity, y component, at grid point (9, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 472 -->
    <ScalarVariable name="farfield.v[10,12]" valueReference="30130" description="Far-field fluid velocity, y component, at grid point (10, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 473 -->
    <ScalarVariable name="farfield.v[11,12]" valueReference="30131" description="Far-field fluid velocity, y component, at grid point (11, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 474 -->
    <ScalarVariable name="farfield.v[1,13]" valueReference="30132" description="Far-field fluid velocity, y component, at grid point (1, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 475 -->
    <ScalarVariable name="farfield.v[2,13]" valueReference="30133" description="Far-field fluid velocity, y component, at grid point (2, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 476 -->
    <ScalarVariable name="farfield.v[3,13]" valueReference="30134" description="Far-field fluid velocity, y component, at grid point (3, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 477 -->
    <ScalarVariable name="farfield.v[4,13]" valueReference="30135" description="Far-field fluid velocity, y component, at grid point (4, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 478 -->
    <ScalarVariable name="farfield.v[5,13]" valueReference="30136" description="Far-field fluid velocity, y component, at grid point (5, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 479 -->
    <ScalarVariable name="farfield.v[6,13]" valueReference="30137" description="Far-field fluid velocity, y component, at grid point (6, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="farfield.v[7,13]" valueReference="30138" description="Far-field fluid velocity, y component, at grid point (7, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="farfield.v[8,13]" valueReference="30139" description="Far-field fluid velocity, y component, at grid point (8, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="farfield.v[9,13]" valueReference="30140" description="Far-field fluid velocity, y component, at grid point (9, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="farfield.v[10,13]" valueReference="30141" description="Far-field fluid velocity, y component, at grid point (10, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="farfield.v[11,13]" valueReference="30142" description="Far-field fluid velocity, y component, at grid point (11, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="farfield.v[1,14]" valueReference="30143" description="Far-field fluid velocity, y component, at grid point (1, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="farfield.v[2,14]" valueReference="30144" description="Far-field fluid velocity, y component, at grid point (2, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="farfield.v[3,14]" valueReference="30145" description="Far-field fluid velocity, y component, at grid point (3, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="farfield.v[4,14]" valueReference="30146" description="Far-field fluid velocity, y component, at grid point (4, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="farfield.v[5,14]" valueReference="30147" description="Far-field fluid velocity, y component, at grid point (5, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="farfield.v[6,14]" valueReference="30148" description="Far-field fluid velocity, y component, at grid point (6, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="farfield.v[7,14]" valueReference="30149" description="Far-field fluid velocity, y component, at grid point (7, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="farfield.v[8,14]" valueReference="30150" description="Far-field fluid velocity, y component, at grid point (8, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="farfield.v[9,14]" valueReference="30151" description="Far-field fluid velocity, y component, at grid point (9, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="farfield.v[10,14]" valueReference="30152" description="Far-field fluid velocity, y component, at grid point (10, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="farfield.v[11,14]" valueReference="30153" description="Far-field fluid velocity, y component, at grid point (11, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="farfield.v[1,15]" valueReference="30154" description="Far-field fluid velocity, y component, at grid point (1, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="farfield.v[2,15]" valueReference="30155" description="Far-field fluid velocity, y component, at grid point (2, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="farfield.v[3,15]" valueReference="30156" description="Far-field fluid velocity, y component, at grid point (3, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="farfield.v[4,15]" valueReference="30157" description="Far-field fluid velocity, y component, at grid point (4, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="farfield.v[5,15]" valueReference="30158" description="Far-field fluid velocity, y component, at grid point (5, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="farfield.v[6,15]" valueReference="30159" description="Far-field fluid velocity, y component, at grid point (6, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="farfield.v[7,15]" valueReference="30160" description="Far-field fluid velocity, y component, at grid point (7, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="farfield.v[8,15]" valueReference="30161" description="Far-field fluid velocity, y component, at grid point (8, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="farfield.v[9,15]" valueReference="30162" description="Far-field fluid velocity, y component, at grid point (9, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="farfield.v[10,15]" valueReference="30163" description="Far-field fluid velocity, y component, at grid point (10, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 506 -->
    <ScalarVariable name="farfield.v[11,15]" valueReference="30164" description="Far-field fluid velocity, y component, at grid point (11, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 507 -->
    <ScalarVariable name="farfield.v[1,16]" valueReference="30165" description="Far-field fluid velocity, y component, at grid point (1, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 508 -->
    <ScalarVariable name="farfield.v[2,16]" valueReference="30166" description="Far-field fluid velocity, y component, at grid point (2, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 509 -->
    <ScalarVariable name="farfield.v[3,16]" valueReference="30167" description="Far-field fluid velocity, y component, at grid point (3, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 510 -->
    <ScalarVariable name="farfield.v[4,16]" valueReference="30168" description="Far-field fluid velocity, y component, at grid point (4, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 511 -->
    <ScalarVariable name="farfield.v[5,16]" valueReference="30169" description="Far-field fluid velocity, y component, at grid point (5, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 512 -->
    <ScalarVariable name="farfield.v[6,16]" valueReference="30170" description="Far-field fluid velocity, y component, at grid point (6, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 513 -->
    <ScalarVariable name="farfield.v[7,16]" valueReference="30171" description="Far-field fluid velocity, y component, at grid point (7, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 514 -->
    <ScalarVariable name="farfield.v[8,16]" valueReference="30172" description="Far-field fluid velocity, y component, at grid point (8, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 515 -->
    <ScalarVariable name="farfield.v[9,16]" valueReference="30173" description="Far-field fluid velocity, y component, at grid point (9, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 516 -->
    <ScalarVariable name="farfield.v[10,16]" valueReference="30174" description="Far-field fluid velocity, y component, at grid point (10, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 517 -->
    <ScalarVariable name="farfield.v[11,16]" valueReference="30175" description="Far-field fluid velocity, y component, at grid point (11, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 518 -->
    <ScalarVariable name="farfield.v[1,17]" valueReference="30176" description="Far-field fluid velocity, y component, at grid point (1, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 519 -->
    <ScalarVariable name="farfield.v[2,17]" valueReference="30177" description="Far-field fluid velocity, y component, at grid point (2, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 520 -->
    <ScalarVariable name="farfield.v[3,17]" valueReference="30178" description="Far-field fluid velocity, y component, at grid point (3, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 521 -->
    <ScalarVariable name="farfield.v[4,17]" valueReference="30179" description="Far-field fluid velocity, y component, at grid point (4, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 522 -->
    <ScalarVariable name="farfield.v[5,17]" valueReference="30180" description="Far-field fluid velocity, y component, at grid point (5, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 523 -->
    <ScalarVariable name="farfield.v[6,17]" valueReference="30181" description="Far-field fluid velocity, y component, at grid point (6, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 524 -->
    <ScalarVariable name="farfield.v[7,17]" valueReference="30182" description="Far-field fluid velocity, y component, at grid point (7, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 525 -->
    <ScalarVariable name="farfield.v[8,17]" valueReference="30183" description="Far-field fluid velocity, y component, at grid point (8, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 526 -->
    <ScalarVariable name="farfield.v[9,17]" valueReference="30184" description="Far-field fluid velocity, y component, at grid point (9, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 527 -->
    <ScalarVariable name="farfield.v[10,17]" valueReference="30185" description="Far-field fluid velocity, y component, at grid point (10, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 528 -->
    <ScalarVariable name="farfield.v[11,17]" valueReference="30186" description="Far-field fluid velocity, y component, at grid point (11, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 529 -->
    <ScalarVariable name="farfield.v[1,18]" valueReference="30187" description="Far-field fluid velocity, y component, at grid point (1, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 530 -->
    <ScalarVariable name="farfield.v[2,18]" valueReference="30188" description="Far-field fluid velocity, y component, at grid point (2, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 531 -->
    <ScalarVariable name="farfield.v[3,18]" valueReference="30189" description="Far-field fluid velocity, y component, at grid point (3, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 532 -->
    <ScalarVariable name="farfield.v[4,18]" valueReference="30190" description="Far-field fluid velocity, y component, at grid point (4, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 533 -->
    <ScalarVariable name="farfield.v[5,18]" valueReference="30191" description="Far-field fluid velocity, y component, at grid point (5, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 534 -->
    <ScalarVariable name="farfield.v[6,18]" valueReference="30192" description="Far-field fluid velocity, y component, at grid point (6, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 535 -->
    <ScalarVariable name="farfield.v[7,18]" valueReference="30193" description="Far-field fluid velocity, y component, at grid point (7, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 536 -->
    <ScalarVariable name="farfield.v[8,18]" valueReference="30194" description="Far-field fluid velocity, y component, at grid point (8, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 537 -->
    <ScalarVariable name="farfield.v[9,18]" valueReference="30195" description="Far-field fluid velocity, y component, at grid point (9, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 538 -->
    <ScalarVariable name="farfield.v[10,18]" valueReference="30196" description="Far-field fluid velocity, y component, at grid point (10, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 539 -->
    <ScalarVariable name="farfield.v[11,18]" valueReference="30197" description="Far-field fluid velocity, y component, at grid point (11, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 540 -->
    <ScalarVariable name="farfield.v[1,19]" valueReference="30198" description="Far-field fluid velocity, y component, at grid point (1, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 541 -->
    <ScalarVariable name="farfield.v[2,19]" valueReference="30199" description="Far-field fluid velocity, y component, at grid point (2, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 542 -->
    <ScalarVariable name="farfield.v[3,19]" valueReference="30200" description="Far-field fluid velocity, y component, at grid point (3, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 543 -->
    <ScalarVariable name="farfield.v[4,19]" valueReference="30201" description="Far-field fluid velocity, y component, at grid point (4, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 544 -->
    <ScalarVariable name="farfield.v[5,19]" valueReference="30202" description="Far-field fluid velocity, y component, at grid point (5, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 545 -->
    <ScalarVariable name="farfield.v[6,19]" valueReference="30203" description="Far-field fluid velocity, y component, at grid point (6, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 546 -->
    <ScalarVariable name="farfield.v[7,19]" valueReference="30204" description="Far-field fluid velocity, y component, at grid point (7, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 547 -->
    <ScalarVariable name="farfield.v[8,19]" valueReference="30205" description="Far-field fluid velocity, y component, at grid point (8, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 548 -->
    <ScalarVariable name="farfield.v[9,19]" valueReference="30206" description="Far-field fluid velocity, y component, at grid point (9, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 549 -->
    <ScalarVariable name="farfield.v[10,19]" valueReference="30207" description="Far-field fluid velocity, y component, at grid point (10, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 550 -->
    <ScalarVariable name="farfield.v[11,19]" valueReference="30208" description="Far-field fluid velocity, y component, at grid point (11, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 551 -->
    <ScalarVariable name="farfield.v[1,20]" valueReference="30209" description="Far-field fluid velocity, y component, at grid point (1, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 552 -->
    <ScalarVariable name="farfield.v[2,20]" valueReference="30210" description="Far-field fluid velocity, y component, at grid point (2, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 553 -->
    <ScalarVariable name="farfield.v[3,20]" valueReference="30211" description="Far-field fluid velocity, y component, at grid point (3, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 554 -->
    <ScalarVariable name="farfield.v[4,20]" valueReference="30212" description="Far-field fluid velocity, y component, at grid point (4, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 555 -->
    <ScalarVariable name="farfield.v[5,20]" valueReference="30213" description="Far-field fluid velocity, y component, at grid point (5, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 556 -->
    <ScalarVariable name="farfield.v[6,20]" valueReference="30214" description="Far-field fluid velocity, y component, at grid point (6, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 557 -->
    <ScalarVariable name="farfield.v[7,20]" valueReference="30215" description="Far-field fluid velocity, y component, at grid point (7, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 558 -->
    <ScalarVariable name="farfield.v[8,20]" valueReference="30216" description="Far-field fluid velocity, y component, at grid point (8, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 559 -->
    <ScalarVariable name="farfield.v[9,20]" valueReference="30217" description="Far-field fluid velocity, y component, at grid point (9, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 560 -->
    <ScalarVariable name="farfield.v[10,20]" valueReference="30218" description="Far-field fluid velocity, y component, at grid point (10, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 561 -->
    <ScalarVariable name="farfield.v[11,20]" valueReference="30219" description="Far-field fluid velocity, y component, at grid point (11, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 562 -->
    <ScalarVariable name="farfield.v[1,21]" valueReference="30220" description="Far-field fluid velocity, y component, at grid point (1, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 563 -->
    <ScalarVariable name="farfield.v[2,21]" valueReference="30221" description="Far-field fluid velocity, y component, at grid point (2, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 564 -->
    <ScalarVariable name="farfield.v[3,21]" valueReference="30222" description="Far-field fluid velocity, y component, at grid point (3, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 565 -->
    <ScalarVariable name="farfield.v[4,21]" valueReference="30223" description="Far-field fluid velocity, y component, at grid point (4, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 566 -->
    <ScalarVariable name="farfield.v[5,21]" valueReference="30224" description="Far-field fluid velocity, y component, at grid point (5, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 567 -->
    <ScalarVariable name="farfield.v[6,21]" valueReference="30225" description="Far-field fluid velocity, y component, at grid point (6, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 568 -->
    <ScalarVariable name="farfield.v[7,21]" valueReference="30226" description="Far-field fluid velocity, y component, at grid point (7, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 569 -->
    <ScalarVariable name="farfield.v[8,21]" valueReference="30227" description="Far-field fluid velocity, y component, at grid point (8, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 570 -->
    <ScalarVariable name="farfield.v[9,21]" valueReference="30228" description="Far-field fluid velocity, y component, at grid point (9, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 571 -->
    <ScalarVariable name="farfield.v[10,21]" valueReference="30229" description="Far-field fluid velocity, y component, at grid point (10, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 572 -->
    <ScalarVariable name="farfield.v[11,21]" valueReference="30230" description="Far-field fluid velocity, y component, at grid point (11, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 573 -->
    <ScalarVariable name="farfield.T[1,1]" valueReference="40000" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 574 -->
    <ScalarVariable name="farfield.T[2,1]" valueReference="40001" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 575 -->
    <ScalarVariable name="farfield.T[3,1]" valueReference="40002" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 576 -->
    <ScalarVariable name="farfield.T[4,1]" valueReference="40003" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 577 -->
    <ScalarVariable name="farfield.T[5,1]" valueReference="40004" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 578 -->
    <ScalarVariable name="farfield.T[6,1]" valueReference="40005" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 579 -->
    <ScalarVariable name="farfield.T[7,1]" valueReference="40006" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 580 -->
    <ScalarVariable name="farfield.T[8,1]" valueReference="40007" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 581 -->
    <ScalarVariable name="farfield.T[9,1]" valueReference="40008" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 582 -->
    <ScalarVariable name="farfield.T[10,1]" valueReference="40009" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 583 -->
    <ScalarVariable name="farfield.T[11,1]" valueReference="40010" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 1) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 584 -->
    <ScalarVariable name="farfield.T[1,2]" valueReference="40011" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 585 -->
    <ScalarVariable name="farfield.T[2,2]" valueReference="40012" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 586 -->
    <ScalarVariable name="farfield.T[3,2]" valueReference="40013" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 587 -->
    <ScalarVariable name="farfield.T[4,2]" valueReference="40014" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 588 -->
    <ScalarVariable name="farfield.T[5,2]" valueReference="40015" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 589 -->
    <ScalarVariable name="farfield.T[6,2]" valueReference="40016" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 590 -->
    <ScalarVariable name="farfield.T[7,2]" valueReference="40017" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 591 -->
    <ScalarVariable name="farfield.T[8,2]" valueReference="40018" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 592 -->
    <ScalarVariable name="farfield.T[9,2]" valueReference="40019" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 593 -->
    <ScalarVariable name="farfield.T[10,2]" valueReference="40020" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 594 -->
    <ScalarVariable name="farfield.T[11,2]" valueReference="40021" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 2) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 595 -->
    <ScalarVariable name="farfield.T[1,3]" valueReference="40022" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 596 -->
    <ScalarVariable name="farfield.T[2,3]" valueReference="40023" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 597 -->
    <ScalarVariable name="farfield.T[3,3]" valueReference="40024" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 598 -->
    <ScalarVariable name="farfield.T[4,3]" valueReference="40025" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 599 -->
    <ScalarVariable name="farfield.T[5,3]" valueReference="40026" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 600 -->
    <ScalarVariable name="farfield.T[6,3]" valueReference="40027" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 601 -->
    <ScalarVariable name="farfield.T[7,3]" valueReference="40028" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 602 -->
    <ScalarVariable name="farfield.T[8,3]" valueReference="40029" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 603 -->
    <ScalarVariable name="farfield.T[9,3]" valueReference="40030" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 604 -->
    <ScalarVariable name="farfield.T[10,3]" valueReference="40031" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 605 -->
    <ScalarVariable name="farfield.T[11,3]" valueReference="40032" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 3) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 606 -->
    <ScalarVariable name="farfield.T[1,4]" valueReference="40033" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 607 -->
    <ScalarVariable name="farfield.T[2,4]" valueReference="40034" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 608 -->
    <ScalarVariable name="farfield.T[3,4]" valueReference="40035" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 609 -->
    <ScalarVariable name="farfield.T[4,4]" valueReference="40036" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 610 -->
    <ScalarVariable name="farfield.T[5,4]" valueReference="40037" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 611 -->
    <ScalarVariable name="farfield.T[6,4]" valueReference="40038" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 612 -->
    <ScalarVariable name="farfield.T[7,4]" valueReference="40039" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 613 -->
    <ScalarVariable name="farfield.T[8,4]" valueReference="40040" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 614 -->
    <ScalarVariable name="farfield.T[9,4]" valueReference="40041" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 615 -->
    <ScalarVariable name="farfield.T[10,4]" valueReference="40042" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 616 -->
    <ScalarVariable name="farfield.T[11,4]" valueReference="40043" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 4) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 617 -->
    <ScalarVariable name="farfield.T[1,5]" valueReference="40044" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 618 -->
    <ScalarVariable name="farfield.T[2,5]" valueReference="40045" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 619 -->
    <ScalarVariable name="farfield.T[3,5]" valueReference="40046" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 620 -->
    <ScalarVariable name="farfield.T[4,5]" valueReference="40047" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 621 -->
    <ScalarVariable name="farfield.T[5,5]" valueReference="40048" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 622 -->
    <ScalarVariable name="farfield.T[6,5]" valueReference="40049" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 623 -->
    <ScalarVariable name="farfield.T[7,5]" valueReference="40050" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 624 -->
    <ScalarVariable name="farfield.T[8,5]" valueReference="40051" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 625 -->
    <ScalarVariable name="farfield.T[9,5]" valueReference="40052" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 626 -->
    <ScalarVariable name="farfield.T[10,5]" valueReference="40053" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 627 -->
    <ScalarVariable name="farfield.T[11,5]" valueReference="40054" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 5) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 628 -->
    <ScalarVariable name="farfield.T[1,6]" valueReference="40055" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 629 -->
    <ScalarVariable name="farfield.T[2,6]" valueReference="40056" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 630 -->
    <ScalarVariable name="farfield.T[3,6]" valueReference="40057" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 631 -->
    <ScalarVariable name="farfield.T[4,6]" valueReference="40058" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 632 -->
    <ScalarVariable name="farfield.T[5,6]" valueReference="40059" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 633 -->
    <ScalarVariable name="farfield.T[6,6]" valueReference="40060" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 634 -->
    <ScalarVariable name="farfield.T[7,6]" valueReference="40061" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 635 -->
    <ScalarVariable name="farfield.T[8,6]" valueReference="40062" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 636 -->
    <ScalarVariable name="farfield.T[9,6]" valueReference="40063" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 637 -->
    <ScalarVariable name="farfield.T[10,6]" valueReference="40064" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 638 -->
    <ScalarVariable name="farfield.T[11,6]" valueReference="40065" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 6) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 639 -->
    <ScalarVariable name="farfield.T[1,7]" valueReference="40066" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 640 -->
    <ScalarVariable name="farfield.T[2,7]" valueReference="40067" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 641 -->
    <ScalarVariable name="farfield.T[3,7]" valueReference="40068" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 642 -->
    <ScalarVariable name="farfield.T[4,7]" valueReference="40069" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 643 -->
    <ScalarVariable name="farfield.T[5,7]" valueReference="40070" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 644 -->
    <ScalarVariable name="farfield.T[6,7]" valueReference="40071" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 645 -->
    <ScalarVariable name="farfield.T[7,7]" valueReference="40072" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 646 -->
    <ScalarVariable name="farfield.T[8,7]" valueReference="40073" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 647 -->
    <ScalarVariable name="farfield.T[9,7]" valueReference="40074" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 648 -->
    <ScalarVariable name="farfield.T[10,7]" valueReference="40075" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 649 -->
    <ScalarVariable name="farfield.T[11,7]" valueReference="40076" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 7) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 650 -->
    <ScalarVariable name="farfield.T[1,8]" valueReference="40077" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 651 -->
    <ScalarVariable name="farfield.T[2,8]" valueReference="40078" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 652 -->
    <ScalarVariable name="farfield.T[3,8]" valueReference="40079" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 653 -->
    <ScalarVariable name="farfield.T[4,8]" valueReference="40080" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 654 -->
    <ScalarVariable name="farfield.T[5,8]" valueReference="40081" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 655 -->
    <ScalarVariable name="farfield.T[6,8]" valueReference="40082" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 656 -->
    <ScalarVariable name="farfield.T[7,8]" valueReference="40083" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 657 -->
    <ScalarVariable name="farfield.T[8,8]" valueReference="40084" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 658 -->
    <ScalarVariable name="farfield.T[9,8]" valueReference="40085" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 659 -->
    <ScalarVariable name="farfield.T[10,8]" valueReference="40086" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 660 -->
    <ScalarVariable name="farfield.T[11,8]" valueReference="40087" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 8) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 661 -->
    <ScalarVariable name="farfield.T[1,9]" valueReference="40088" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 662 -->
    <ScalarVariable name="farfield.T[2,9]" valueReference="40089" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 663 -->
    <ScalarVariable name="farfield.T[3,9]" valueReference="40090" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 664 -->
    <ScalarVariable name="farfield.T[4,9]" valueReference="40091" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 665 -->
    <ScalarVariable name="farfield.T[5,9]" valueReference="40092" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 666 -->
    <ScalarVariable name="farfield.T[6,9]" valueReference="40093" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 667 -->
    <ScalarVariable name="farfield.T[7,9]" valueReference="40094" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 668 -->
    <ScalarVariable name="farfield.T[8,9]" valueReference="40095" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 669 -->
    <ScalarVariable name="farfield.T[9,9]" valueReference="40096" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 670 -->
    <ScalarVariable name="farfield.T[10,9]" valueReference="40097" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 671 -->
    <ScalarVariable name="farfield.T[11,9]" valueReference="40098" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 9) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 672 -->
    <ScalarVariable name="farfield.T[1,10]" valueReference="40099" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 673 -->
    <ScalarVariable name="farfield.T[2,10]" valueReference="40100" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 674 -->
    <ScalarVariable name="farfield.T[3,10]" valueReference="40101" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 675 -->
    <ScalarVariable name="farfield.T[4,10]" valueReference="40102" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 676 -->
    <ScalarVariable name="farfield.T[5,10]" valueReference="40103" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 677 -->
    <ScalarVariable name="farfield.T[6,10]" valueReference="40104" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 678 -->
    <ScalarVariable name="farfield.T[7,10]" valueReference="40105" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 679 -->
    <ScalarVariable name="farfield.T[8,10]" valueReference="40106" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 680 -->
    <ScalarVariable name="farfield.T[9,10]" valueReference="40107" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 681 -->
    <ScalarVariable name="farfield.T[10,10]" valueReference="40108" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 682 -->
    <ScalarVariable name="farfield.T[11,10]" valueReference="40109" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 10) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 683 -->
    <ScalarVariable name="farfield.T[1,11]" valueReference="40110" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 684 -->
    <ScalarVariable name="farfield.T[2,11]" valueReference="40111" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 685 -->
    <ScalarVariable name="farfield.T[3,11]" valueReference="40112" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 686 -->
    <ScalarVariable name="farfield.T[4,11]" valueReference="40113" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 687 -->
    <ScalarVariable name="farfield.T[5,11]" valueReference="40114" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 688 -->
    <ScalarVariable name="farfield.T[6,11]" valueReference="40115" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 689 -->
    <ScalarVariable name="farfield.T[7,11]" valueReference="40116" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 690 -->
    <ScalarVariable name="farfield.T[8,11]" valueReference="40117" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 691 -->
    <ScalarVariable name="farfield.T[9,11]" valueReference="40118" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 692 -->
    <ScalarVariable name="farfield.T[10,11]" valueReference="40119" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 693 -->
    <ScalarVariable name="farfield.T[11,11]" valueReference="40120" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 11) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 694 -->
    <ScalarVariable name="farfield.T[1,12]" valueReference="40121" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 695 -->
    <ScalarVariable name="farfield.T[2,12]" valueReference="40122" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 696 -->
    <ScalarVariable name="farfield.T[3,12]" valueReference="40123" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 697 -->
    <ScalarVariable name="farfield.T[4,12]" valueReference="40124" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 698 -->
    <ScalarVariable name="farfield.T[5,12]" valueReference="40125" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 699 -->
    <ScalarVariable name="farfield.T[6,12]" valueReference="40126" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 700 -->
    <ScalarVariable name="farfield.T[7,12]" valueReference="40127" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 701 -->
    <ScalarVariable name="farfield.T[8,12]" valueReference="40128" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 702 -->
    <ScalarVariable name="farfield.T[9,12]" valueReference="40129" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 703 -->
    <ScalarVariable name="farfield.T[10,12]" valueReference="40130" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 704 -->
    <ScalarVariable name="farfield.T[11,12]" valueReference="40131" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 12) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 705 -->
    <ScalarVariable name="farfield.T[1,13]" valueReference="40132" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 706 -->
    <ScalarVariable name="farfield.T[2,13]" valueReference="40133" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 707 -->
    <ScalarVariable name="farfield.T[3,13]" valueReference="40134" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 708 -->
    <ScalarVariable name="farfield.T[4,13]" valueReference="40135" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 709 -->
    <ScalarVariable name="farfield.T[5,13]" valueReference="40136" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 710 -->
    <ScalarVariable name="farfield.T[6,13]" valueReference="40137" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 711 -->
    <ScalarVariable name="farfield.T[7,13]" valueReference="40138" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 712 -->
    <ScalarVariable name="farfield.T[8,13]" valueReference="40139" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 713 -->
    <ScalarVariable name="farfield.T[9,13]" valueReference="40140" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 714 -->
    <ScalarVariable name="farfield.T[10,13]" valueReference="40141" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 715 -->
    <ScalarVariable name="farfield.T[11,13]" valueReference="40142" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 13) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 716 -->
    <ScalarVariable name="farfield.T[1,14]" valueReference="40143" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 717 -->
    <ScalarVariable name="farfield.T[2,14]" valueReference="40144" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 718 -->
    <ScalarVariable name="farfield.T[3,14]" valueReference="40145" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 719 -->
    <ScalarVariable name="farfield.T[4,14]" valueReference="40146" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 720 -->
    <ScalarVariable name="farfield.T[5,14]" valueReference="40147" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 721 -->
    <ScalarVariable name="farfield.T[6,14]" valueReference="40148" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 722 -->
    <ScalarVariable name="farfield.T[7,14]" valueReference="40149" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 723 -->
    <ScalarVariable name="farfield.T[8,14]" valueReference="40150" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 724 -->
    <ScalarVariable name="farfield.T[9,14]" valueReference="40151" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 725 -->
    <ScalarVariable name="farfield.T[10,14]" valueReference="40152" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 726 -->
    <ScalarVariable name="farfield.T[11,14]" valueReference="40153" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 14) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 727 -->
    <ScalarVariable name="farfield.T[1,15]" valueReference="40154" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 728 -->
    <ScalarVariable name="farfield.T[2,15]" valueReference="40155" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 729 -->
    <ScalarVariable name="farfield.T[3,15]" valueReference="40156" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 730 -->
    <ScalarVariable name="farfield.T[4,15]" valueReference="40157" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 731 -->
    <ScalarVariable name="farfield.T[5,15]" valueReference="40158" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 732 -->
    <ScalarVariable name="farfield.T[6,15]" valueReference="40159" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 733 -->
    <ScalarVariable name="farfield.T[7,15]" valueReference="40160" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 734 -->
    <ScalarVariable name="farfield.T[8,15]" valueReference="40161" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 735 -->
    <ScalarVariable name="farfield.T[9,15]" valueReference="40162" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 736 -->
    <ScalarVariable name="farfield.T[10,15]" valueReference="40163" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 737 -->
    <ScalarVariable name="farfield.T[11,15]" valueReference="40164" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 15) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 738 -->
    <ScalarVariable name="farfield.T[1,16]" valueReference="40165" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 739 -->
    <ScalarVariable name="farfield.T[2,16]" valueReference="40166" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 740 -->
    <ScalarVariable name="farfield.T[3,16]" valueReference="40167" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 741 -->
    <ScalarVariable name="farfield.T[4,16]" valueReference="40168" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 742 -->
    <ScalarVariable name="farfield.T[5,16]" valueReference="40169" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 743 -->
    <ScalarVariable name="farfield.T[6,16]" valueReference="40170" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 744 -->
    <ScalarVariable name="farfield.T[7,16]" valueReference="40171" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 745 -->
    <ScalarVariable name="farfield.T[8,16]" valueReference="40172" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 746 -->
    <ScalarVariable name="farfield.T[9,16]" valueReference="40173" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 747 -->
    <ScalarVariable name="farfield.T[10,16]" valueReference="40174" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 748 -->
    <ScalarVariable name="farfield.T[11,16]" valueReference="40175" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 16) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 749 -->
    <ScalarVariable name="farfield.T[1,17]" valueReference="40176" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 750 -->
    <ScalarVariable name="farfield.T[2,17]" valueReference="40177" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 751 -->
    <ScalarVariable name="farfield.T[3,17]" valueReference="40178" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 752 -->
    <ScalarVariable name="farfield.T[4,17]" valueReference="40179" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 753 -->
    <ScalarVariable name="farfield.T[5,17]" valueReference="40180" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 754 -->
    <ScalarVariable name="farfield.T[6,17]" valueReference="40181" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 755 -->
    <ScalarVariable name="farfield.T[7,17]" valueReference="40182" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 756 -->
    <ScalarVariable name="farfield.T[8,17]" valueReference="40183" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 757 -->
    <ScalarVariable name="farfield.T[9,17]" valueReference="40184" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 758 -->
    <ScalarVariable name="farfield.T[10,17]" valueReference="40185" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 759 -->
    <ScalarVariable name="farfield.T[11,17]" valueReference="40186" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 17) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 760 -->
    <ScalarVariable name="farfield.T[1,18]" valueReference="40187" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 761 -->
    <ScalarVariable name="farfield.T[2,18]" valueReference="40188" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 762 -->
    <ScalarVariable name="farfield.T[3,18]" valueReference="40189" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 763 -->
    <ScalarVariable name="farfield.T[4,18]" valueReference="40190" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 764 -->
    <ScalarVariable name="farfield.T[5,18]" valueReference="40191" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 765 -->
    <ScalarVariable name="farfield.T[6,18]" valueReference="40192" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 766 -->
    <ScalarVariable name="farfield.T[7,18]" valueReference="40193" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 767 -->
    <ScalarVariable name="farfield.T[8,18]" valueReference="40194" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 768 -->
    <ScalarVariable name="farfield.T[9,18]" valueReference="40195" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 769 -->
    <ScalarVariable name="farfield.T[10,18]" valueReference="40196" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 770 -->
    <ScalarVariable name="farfield.T[11,18]" valueReference="40197" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 18) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 771 -->
    <ScalarVariable name="farfield.T[1,19]" valueReference="40198" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 772 -->
    <ScalarVariable name="farfield.T[2,19]" valueReference="40199" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 773 -->
    <ScalarVariable name="farfield.T[3,19]" valueReference="40200" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 774 -->
    <ScalarVariable name="farfield.T[4,19]" valueReference="40201" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 775 -->
    <ScalarVariable name="farfield.T[5,19]" valueReference="40202" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 776 -->
    <ScalarVariable name="farfield.T[6,19]" valueReference="40203" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 777 -->
    <ScalarVariable name="farfield.T[7,19]" valueReference="40204" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 778 -->
    <ScalarVariable name="farfield.T[8,19]" valueReference="40205" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 779 -->
    <ScalarVariable name="farfield.T[9,19]" valueReference="40206" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 780 -->
    <ScalarVariable name="farfield.T[10,19]" valueReference="40207" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 781 -->
    <ScalarVariable name="farfield.T[11,19]" valueReference="40208" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 19) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 782 -->
    <ScalarVariable name="farfield.T[1,20]" valueReference="40209" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 783 -->
    <ScalarVariable name="farfield.T[2,20]" valueReference="40210" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 784 -->
    <ScalarVariable name="farfield.T[3,20]" valueReference="40211" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 785 -->
    <ScalarVariable name="farfield.T[4,20]" valueReference="40212" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 786 -->
    <ScalarVariable name="farfield.T[5,20]" valueReference="40213" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 787 -->
    <ScalarVariable name="farfield.T[6,20]" valueReference="40214" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 788 -->
    <ScalarVariable name="farfield.T[7,20]" valueReference="40215" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 789 -->
    <ScalarVariable name="farfield.T[8,20]" valueReference="40216" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 790 -->
    <ScalarVariable name="farfield.T[9,20]" valueReference="40217" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 791 -->
    <ScalarVariable name="farfield.T[10,20]" valueReference="40218" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 792 -->
    <ScalarVariable name="farfield.T[11,20]" valueReference="40219" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 20) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 793 -->
    <ScalarVariable name="farfield.T[1,21]" valueReference="40220" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (1, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 794 -->
    <ScalarVariable name="farfield.T[2,21]" valueReference="40221" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (2, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 795 -->
    <ScalarVariable name="farfield.T[3,21]" valueReference="40222" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (3, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 796 -->
    <ScalarVariable name="farfield.T[4,21]" valueReference="40223" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (4, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 797 -->
    <ScalarVariable name="farfield.T[5,21]" valueReference="40224" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (5, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 798 -->
    <ScalarVariable name="farfield.T[6,21]" valueReference="40225" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (6, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 799 -->
    <ScalarVariable name="farfield.T[7,21]" valueReference="40226" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (7, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 800 -->
    <ScalarVariable name="farfield.T[8,21]" valueReference="40227" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (8, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 801 -->
    <ScalarVariable name="farfield.T[9,21]" valueReference="40228" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (9, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 802 -->
    <ScalarVariable name="farfield.T[10,21]" valueReference="40229" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (10, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
    <!-- 803 -->
    <ScalarVariable name="farfield.T[11,21]" valueReference="40230" description="Far-field temperature (the thermal walls of kind farfield; start 550 K) at grid point (11, 21) of 11 × 21 spanning [0, domain.width] × [0, domain.height]; the wall velocities when farfield.enabled, the wall temperatures of the thermal walls of kind farfield" causality="input" variability="continuous">
      <Real unit="K" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
