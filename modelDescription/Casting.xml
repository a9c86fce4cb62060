<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Casting"
  guid="{1bc6bd9f-6625-535a-a40d-729ce8759d83}"
  description="Casting-scale solidification of an A356 plate: energy with latent heat, multicomponent mushy zone (lever rule or Scheil), eutectic plateau; cooling rate, thermal gradient, solidification time, Niyama criterion, optional mushy-zone flow, macrosegregation and hydrogen microporosity (physics.porosity: pore volume fraction and diameter at the probe, the casting porosity f_P), and a sampling window of the temperature, superficial velocity, liquid fraction and porosity fields (PHYSICS.md part A); window.x0, window.y0, window.width and window.height are tunable, so a master moves the window between steps. Inputs origin.x, origin.y, origin.density: the bifilm feedback, pore origins an external model adds in the window; origin.density is cumulative (1/m3 requested so far), each fmi2DoStep adds its increase since the previous step at (origin.x, origin.y) before advancing; a decrease, a non-finite value, an increase with physics.porosity off or with the point outside the window is an fmi2Error that leaves the state untouched"
  version="0.1.0"
  generationTool="castfmu-fmi2 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Casting"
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="K/s">
      <BaseUnit s="-1" K="1"/>
    </Unit>
    <Unit name="K/m">
      <BaseUnit m="-1" K="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="J/kg">
      <BaseUnit m="2" s="-2"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="J/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="W/(m.K)">
      <BaseUnit kg="1" m="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="W/(m2.K)">
      <BaseUnit kg="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="1/K">
      <BaseUnit K="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="1/m3">
      <BaseUnit m="-3"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="J/mol">
      <BaseUnit kg="1" m="2" s="-2" mol="-1"/>
    </Unit>
    <Unit name="cc/100g">
      <BaseUnit kg="-1" m="3"/>
    </Unit>
    <Unit name="wt%">
      <BaseUnit/>
    </Unit>
    <Unit name="K/wt%">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="1/wt%">
      <BaseUnit/>
    </Unit>
    <Unit name="K0.5.s0.5/m">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events: instantiation, initialization, reset, FMU states"/>
    <Category name="logStatusWarning" description="Messages of functions returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of functions returning fmi2Discard (a step not completed)"/>
    <Category name="logStatusError" description="Messages of functions returning fmi2Error (logged unless switched off explicitly)"/>
    <Category name="logStatusFatal" description="Messages of functions returning fmi2Fatal (logged unless switched off explicitly)"/>
    <Category name="logAll" description="Every category"/>
    <Category name="logSolver" description="Solver progress: sub-steps, Newton iterations, step-size cuts"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="3000.0" stepSize="1.0"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="preset" valueReference="1000" description="Speed/accuracy preset: mesh, time step and tolerance where not given (0 = fast, 1 = balanced, 2 = accurate)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="domain.width" valueReference="1001" description="Casting width along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10.0" start="0.026"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="domain.height" valueReference="1002" description="Casting height along y (gravity along -y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10.0" start="0.3"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="mesh.nx" valueReference="1003" description="Cells along x (0 = from preset) (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4000" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="mesh.ny" valueReference="1004" description="Cells along y (0 = from preset) (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4000" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="mesh.grading_x" valueReference="1005" description="Last/first cell width ratio along x (0 = from preset, uniform) (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="mesh.grading_y" valueReference="1006" description="Last/first cell height ratio along y (0 = from preset, uniform) (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="alloy.t_melt" valueReference="1007" description="Melting point of the solvent (pure Al 933.5 K)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="200.0" max="4000.0" start="933.5"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="alloy.latent_heat" valueReference="1008" description="Latent heat of fusion at t_melt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/kg" min="0.0" max="10000000.0" start="389000.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="alloy.rho_l" valueReference="1009" description="Liquid density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="100.0" max="30000.0" start="2420.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="alloy.rho_s" valueReference="1010" description="Solid density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="100.0" max="30000.0" start="2580.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="alloy.c_l" valueReference="1011" description="Liquid specific heat" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" min="50.0" max="10000.0" start="1180.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="alloy.c_s" valueReference="1012" description="Solid specific heat" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" min="50.0" max="10000.0" start="1100.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="alloy.k_l" valueReference="1013" description="Liquid thermal conductivity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m.K)" min="0.1" max="2000.0" start="80.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="alloy.k_s" valueReference="1014" description="Solid thermal conductivity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m.K)" min="0.1" max="2000.0" start="150.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="alloy.microsegregation" valueReference="1015" description="Microsegregation model of the solutes (0 = lever, 1 = scheil)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="alloy.si.c0" valueReference="1016" description="Nominal Si content (0 with Mg 0 = pure metal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="wt%" min="0.0" max="100.0" start="7.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="alloy.si.k" valueReference="1017" description="Si partition coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.13"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="alloy.si.m" valueReference="1018" description="Si liquidus slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K/wt%" min="-1000.0" max="0.0" start="-6.62"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="alloy.si.c_eutectic" valueReference="1019" description="Eutectic Si content of the liquid" causality="parameter" variability="fixed" initial="exact">
      <Real unit="wt%" min="0.0" max="100.0" start="12.6"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="alloy.mg.c0" valueReference="1020" description="Nominal Mg content" causality="parameter" variability="fixed" initial="exact">
      <Real unit="wt%" min="0.0" max="100.0" start="0.35"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="alloy.mg.k" valueReference="1021" description="Mg partition coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.45"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="alloy.mg.m" valueReference="1022" description="Mg liquidus slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K/wt%" min="-1000.0" max="0.0" start="-5.9"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="alloy.si.beta_c" valueReference="1023" description="Solutal expansion coefficient of Si in the liquid (2.2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/wt%" min="-0.1" max="0.1" start="-0.00075"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="alloy.si.diffusivity" valueReference="1024" description="Liquid diffusion coefficient of Si (2.4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" min="0.0" max="0.001" start="3e-9"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="alloy.mg.beta_c" valueReference="1025" description="Solutal expansion coefficient of Mg in the liquid (2.2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/wt%" min="-0.1" max="0.1" start="0.005"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="alloy.mg.diffusivity" valueReference="1026" description="Liquid diffusion coefficient of Mg (2.4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" min="0.0" max="0.001" start="3e-9"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="alloy.h.c0" valueReference="1027" description="Initial dissolved hydrogen, cc(STP) per 100 g" causality="parameter" variability="fixed" initial="exact">
      <Real unit="cc/100g" min="0.0" max="10.0" start="0.25"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="alloy.h.k" valueReference="1028" description="Hydrogen partition coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.069"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="alloy.h.d0_liquid" valueReference="1029" description="Prefactor of the liquid hydrogen diffusivity D0 exp(-Q/(R T))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" min="0.0" max="1.0" start="0.000234"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="alloy.h.q_liquid" valueReference="1030" description="Activation energy of the liquid hydrogen diffusivity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/mol" min="0.0" max="1000000.0" start="62760.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="alloy.h.d0_solid" valueReference="1031" description="Arrhenius prefactor of the solid hydrogen diffusivity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" min="0.0" max="1.0" start="4.58e-6"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="alloy.h.q_solid" valueReference="1032" description="Activation energy of the solid hydrogen diffusivity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/mol" min="0.0" max="1000000.0" start="37030.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="initial.temperature" valueReference="1033" description="Initial uniform temperature" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="958.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="boundary.left.kind" valueReference="1034" description="Thermal condition of the left wall (0 = insulated, 1 = fixed, 2 = convective)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="boundary.left.temperature" valueReference="1035" description="Wall temperature (kind = fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="300.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="boundary.left.htc" valueReference="1036" description="Heat-transfer coefficient to the ambient (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" max="100000000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="boundary.left.ambient" valueReference="1037" description="Ambient temperature (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="300.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="boundary.left.open" valueReference="1038" description="Flow: an opening feeding the shrinkage (stress-free) instead of a no-slip wall" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="boundary.right.kind" valueReference="1039" description="Thermal condition of the right wall (0 = insulated, 1 = fixed, 2 = convective)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="boundary.right.temperature" valueReference="1040" description="Wall temperature (kind = fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="300.0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="boundary.right.htc" valueReference="1041" description="Heat-transfer coefficient to the ambient (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" max="100000000.0" start="50.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="boundary.right.ambient" valueReference="1042" description="Ambient temperature (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="300.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="boundary.right.open" valueReference="1043" description="Flow: an opening feeding the shrinkage (stress-free) instead of a no-slip wall" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="boundary.bottom.kind" valueReference="1044" description="Thermal condition of the bottom wall (0 = insulated, 1 = fixed, 2 = convective)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="boundary.bottom.temperature" valueReference="1045" description="Wall temperature (kind = fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="300.0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="boundary.bottom.htc" valueReference="1046" description="Heat-transfer coefficient to the ambient (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" max="100000000.0" start="3000.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="boundary.bottom.ambient" valueReference="1047" description="Ambient temperature (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="300.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="boundary.bottom.open" valueReference="1048" description="Flow: an opening feeding the shrinkage (stress-free) instead of a no-slip wall" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="boundary.top.kind" valueReference="1049" description="Thermal condition of the top wall (0 = insulated, 1 = fixed, 2 = convective)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="boundary.top.temperature" valueReference="1050" description="Wall temperature (kind = fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="300.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="boundary.top.htc" valueReference="1051" description="Heat-transfer coefficient to the ambient (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="boundary.top.ambient" valueReference="1052" description="Ambient temperature (kind = convective)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="0.0" max="10000.0" start="300.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="boundary.top.open" valueReference="1053" description="Flow: an opening feeding the shrinkage (stress-free) instead of a no-slip wall" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="time.end" valueReference="1054" description="End time of a native run" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="100000000.0" start="3000.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="time.dt" valueReference="1055" description="Internal time step (0 = from preset) (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="time.stop_when_solid" valueReference="1056" description="Stop a native run when the casting is fully solid" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="solver.tolerance" valueReference="1057" description="Newton tolerance: largest cell energy residual as a temperature (0 = from preset) (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="solver.max_iterations" valueReference="1058" description="Newton iterations per sub-step before it is halved" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="30"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="solver.coupling_tolerance" valueReference="1059" description="Energy-solute-flow coupling: largest liquid-fraction change between iterations" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-14" max="0.1" start="0.0001"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="solver.coupling_iterations" valueReference="1060" description="Coupling iterations per sub-step before it is halved" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="20"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="physics.flow" valueReference="1061" description="Model the liquid and mushy-zone flow (2.1)-(2.2)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="physics.solutes.si" valueReference="1062" description="Transport silicon (2.4)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="physics.solutes.mg" valueReference="1063" description="Transport magnesium (2.4)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="physics.solutes.h" valueReference="1064" description="Transport dissolved hydrogen (2.4)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="flow.viscosity" valueReference="1065" description="Liquid dynamic viscosity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0.0001" max="10.0" start="0.0013"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="flow.lambda2" valueReference="1066" description="Secondary dendrite arm spacing of the Kozeny-Carman permeability" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-7" max="0.01" start="3e-5"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="flow.beta_t" valueReference="1067" description="Thermal expansion coefficient of the liquid" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/K" min="-0.01" max="0.01" start="0.00012"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="flow.t_ref" valueReference="1068" description="Boussinesq reference temperature (0 = the liquidus) (0 = from preset)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="flow.buoyancy_scale" valueReference="1069" description="Multiplier of the buoyancy force (0 = off, 1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="flow.gravity" valueReference="1070" description="Gravitational acceleration along -y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="1000.0" start="9.81"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="flow.lambda2_coefficient" valueReference="1071" description="a of lambda2 = a (cooling rate in K/s)^(-n) from the local cooling rate (0 = constant flow.lambda2); unit m at 1 K/s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="flow.lambda2_exponent" valueReference="1072" description="n of lambda2 = a (cooling rate)^(-n)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="2.0" start="0.3333333333333333"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="flow.ambient_pressure" valueReference="1073" description="Pressure at the open top" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" max="1000000000.0" start="101325.0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="physics.porosity" valueReference="1074" description="Hydrogen microporosity (2.5)-(2.12); needs physics.solutes.h" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="porosity.d0" valueReference="1075" description="Initial pore diameter d0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.001" start="3e-6"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="porosity.n0" valueReference="1076" description="Initial inclusion density n0 (inside the inclusion box)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m3" min="0.0" max="1e18" start="200000000000.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="porosity.alpha" valueReference="1077" description="Pore shape factor alpha (2.10) in the mushy zone" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="porosity.sigma" valueReference="1078" description="Pore-liquid surface tension" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.01" max="5.0" start="0.86"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="porosity.solubility_factor" valueReference="1079" description="Alloy correction f of the hydrogen solubility C = f S(T) sqrt(p/p0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="porosity.origin" valueReference="1080" description="Pore origin criterion (2.5b): the Sievert pressure must exceed p + 2 sigma/r0 (laplace) or p (sievert) (0 = laplace, 1 = sievert)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="porosity.flux" valueReference="1081" description="Radial hydrogen gradient at the pore (2.9) (0 = boundary-layer, 1 = epstein-plesset, 2 = similarity)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="porosity.gas_pressure" valueReference="1082" description="Gas pressure of the pore volume rate (2.7) (0 = sievert, 1 = mechanical)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="porosity.pressure" valueReference="1083" description="Liquid pressure seen by the pores (0 = metallostatic, 1 = flow)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="porosity.confinement" valueReference="1084" description="Bound of the pore interface curvature in the mushy zone (arm-spacing: radius at most lambda2/2) (0 = free, 1 = arm-spacing)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="porosity.lambda2_coefficient" valueReference="1085" description="a of the pores&apos; arm spacing lambda2 = a (mean mushy cooling rate in K/s)^(-n) (0 = constant flow.lambda2); unit m at 1 K/s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="porosity.lambda2_exponent" valueReference="1086" description="n of the pores&apos; arm spacing lambda2 = a (mean mushy cooling rate)^(-n)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.3333333333333333"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="porosity.inclusion_partition" valueReference="1087" description="Partition coefficient of the inclusions (1 = engulfed by the solid)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="porosity.inclusion_x_min" valueReference="1088" description="Inclusion box: lowest x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="porosity.inclusion_x_max" valueReference="1089" description="Inclusion box: highest x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="porosity.inclusion_y_min" valueReference="1090" description="Inclusion box: lowest y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="porosity.inclusion_y_max" valueReference="1091" description="Inclusion box: highest y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="probe.x" valueReference="1092" description="Probe x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.013"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="probe.y" valueReference="1093" description="Probe y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="window.x0" valueReference="1094" description="Sampling window lower-left x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.003"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="window.y0" valueReference="1095" description="Sampling window lower-left y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.04"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="window.width" valueReference="1096" description="Sampling window width" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="window.height" valueReference="1097" description="Sampling window height" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.04"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="probe.T" valueReference="1" description="Temperature at the probe" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="probe.liquid_fraction" valueReference="2" description="Liquid volume fraction g_l at the probe" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="probe.cooling_rate" valueReference="3" description="Local cooling rate -dT/dt at the probe" causality="output" variability="continuous" initial="calculated">
      <Real unit="K/s"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="probe.gradient" valueReference="4" description="Thermal gradient |grad T| at the probe" causality="output" variability="continuous" initial="calculated">
      <Real unit="K/m"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="probe.solidification_time" valueReference="5" description="Local solidification time at the probe (liquidus to end of solidification; -1 until solid)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="probe.niyama" valueReference="6" description="Niyama criterion G/sqrt(-dT/dt) at the probe, taken when it passes T_sol + 0.1 (T_liq - T_sol); -1 until then" causality="output" variability="continuous" initial="calculated">
      <Real unit="K0.5.s0.5/m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="casting.solid_fraction" valueReference="20" description="Solid volume fraction of the whole casting" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="casting.enthalpy" valueReference="21" description="Total enthalpy of the casting per metre of depth (PHYSICS.md (2.3))" causality="output" variability="continuous" initial="calculated">
      <Real unit="J/m"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="casting.boundary_heat_in" valueReference="22" description="Heat that entered through the walls since the start, per metre of depth (negative when cooling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J/m"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="casting.min_niyama" valueReference="23" description="Lowest Niyama value over the cells evaluated so far (-1 until the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K0.5.s0.5/m"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="casting.solidification_end" valueReference="24" description="Time at which the whole casting became solid (-1 until then)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="casting.fully_solid" valueReference="25" description="The whole casting is solid" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="solver.substeps" valueReference="26" description="Internal sub-steps taken by the last fmi2DoStep" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="probe.u" valueReference="7" description="Superficial liquid velocity u = g_l v_l along x at the probe (zero without flow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="probe.v" valueReference="8" description="Superficial liquid velocity along y at the probe (zero without flow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="probe.pressure" valueReference="9" description="Pressure at the probe: the flow solution, or without flow the metallostatic pressure below the open top" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="casting.max_speed" valueReference="27" description="Largest superficial liquid speed in the casting" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="casting.advected_heat_in" valueReference="28" description="Heat carried into the casting by the liquid flow since the start, per metre of depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="J/m"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="probe.segregation_si" valueReference="10" description="Si macrosegregation (mixture concentration - nominal) at the probe (zero unless Si is transported)" causality="output" variability="continuous" initial="calculated">
      <Real unit="wt%"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="probe.segregation_mg" valueReference="11" description="Mg macrosegregation at the probe (zero unless Mg is transported)" causality="output" variability="continuous" initial="calculated">
      <Real unit="wt%"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="casting.max_segregation_si" valueReference="29" description="Largest Si macrosegregation in the casting" causality="output" variability="continuous" initial="calculated">
      <Real unit="wt%"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="casting.min_segregation_si" valueReference="30" description="Smallest (most negative) Si macrosegregation in the casting" causality="output" variability="continuous" initial="calculated">
      <Real unit="wt%"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="casting.fed_volume" valueReference="31" description="Melt volume fed through open walls since the start, per metre of depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="casting.unfed_shrinkage" valueReference="32" description="Shrinkage of liquid pockets cut off from every opening since the start, per metre of depth (where shrinkage porosity forms)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="probe.porosity" valueReference="12" description="Hydrogen pore volume fraction N V_P at the probe (PHYSICS.md (2.11) integrand; zero when physics.porosity is off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="probe.pore_diameter" valueReference="13" description="Mean pore diameter in the cell containing the probe (zero when physics.porosity is off or before a pore originated there)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="probe.hydrogen" valueReference="14" description="Hydrogen dissolved in the liquid at the probe, C_l,H, cc(STP) per 100 g (zero unless physics.solutes.h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="cc/100g"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="casting.porosity" valueReference="33" description="Porosity of the whole casting f_P = (1/V) integral of N V_P (PHYSICS.md (2.11); zero when physics.porosity is off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="casting.max_porosity" valueReference="34" description="Largest pore volume fraction of any cell (zero when physics.porosity is off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="casting.pore_hydrogen" valueReference="35" description="Hydrogen held in the pores per metre of depth: with the dissolved hydrogen it closes the hydrogen balance (2.12) (zero when physics.porosity is off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="casting.dissolved_hydrogen" valueReference="36" description="Hydrogen dissolved in liquid and solid per metre of depth (zero unless physics.solutes.h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="casting.fed_hydrogen" valueReference="37" description="Hydrogen carried in by the melt fed through open walls since the start, per metre of depth: dissolved + pores - fed is the hydrogen at t = 0 (2.12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="window.T[1,1]" valueReference="10000" description="Temperature at window grid point (1, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="window.T[2,1]" valueReference="10001" description="Temperature at window grid point (2, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="window.T[3,1]" valueReference="10002" description="Temperature at window grid point (3, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="window.T[4,1]" valueReference="10003" description="Temperature at window grid point (4, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="window.T[5,1]" valueReference="10004" description="Temperature at window grid point (5, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="window.T[6,1]" valueReference="10005" description="Temperature at window grid point (6, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="window.T[7,1]" valueReference="10006" description="Temperature at window grid point (7, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="window.T[8,1]" valueReference="10007" description="Temperature at window grid point (8, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="window.T[9,1]" valueReference="10008" description="Temperature at window grid point (9, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="window.T[10,1]" valueReference="10009" description="Temperature at window grid point (10, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="window.T[11,1]" valueReference="10010" description="Temperature at window grid point (11, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="window.T[1,2]" valueReference="10011" description="Temperature at window grid point (1, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="window.T[2,2]" valueReference="10012" description="Temperature at window grid point (2, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="window.T[3,2]" valueReference="10013" description="Temperature at window grid point (3, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="window.T[4,2]" valueReference="10014" description="Temperature at window grid point (4, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="window.T[5,2]" valueReference="10015" description="Temperature at window grid point (5, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="window.T[6,2]" valueReference="10016" description="Temperature at window grid point (6, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="window.T[7,2]" valueReference="10017" description="Temperature at window grid point (7, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="window.T[8,2]" valueReference="10018" description="Temperature at window grid point (8, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="window.T[9,2]" valueReference="10019" description="Temperature at window grid point (9, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="window.T[10,2]" valueReference="10020" description="Temperature at window grid point (10, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="window.T[11,2]" valueReference="10021" description="Temperature at window grid point (11, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="window.T[1,3]" valueReference="10022" description="Temperature at window grid point (1, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="window.T[2,3]" valueReference="10023" description="Temperature at window grid point (2, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="window.T[3,3]" valueReference="10024" description="Temperature at window grid point (3, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="window.T[4,3]" valueReference="10025" description="Temperature at window grid point (4, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="window.T[5,3]" valueReference="10026" description="Temperature at window grid point (5, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="window.T[6,3]" valueReference="10027" description="Temperature at window grid point (6, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="window.T[7,3]" valueReference="10028" description="Temperature at window grid point (7, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="window.T[8,3]" valueReference="10029" description="Temperature at window grid point (8, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="window.T[9,3]" valueReference="10030" description="Temperature at window grid point (9, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="window.T[10,3]" valueReference="10031" description="Temperature at window grid point (10, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="window.T[11,3]" valueReference="10032" description="Temperature at window grid point (11, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="window.T[1,4]" valueReference="10033" description="Temperature at window grid point (1, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="window.T[2,4]" valueReference="10034" description="Temperature at window grid point (2, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="window.T[3,4]" valueReference="10035" description="Temperature at window grid point (3, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="window.T[4,4]" valueReference="10036" description="Temperature at window grid point (4, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="window.T[5,4]" valueReference="10037" description="Temperature at window grid point (5, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="window.T[6,4]" valueReference="10038" description="Temperature at window grid point (6, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="window.T[7,4]" valueReference="10039" description="Temperature at window grid point (7, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="window.T[8,4]" valueReference="10040" description="Temperature at window grid point (8, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="window.T[9,4]" valueReference="10041" description="Temperature at window grid point (9, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="window.T[10,4]" valueReference="10042" description="Temperature at window grid point (10, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="window.T[11,4]" valueReference="10043" description="Temperature at window grid point (11, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="window.T[1,5]" valueReference="10044" description="Temperature at window grid point (1, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="window.T[2,5]" valueReference="10045" description="Temperature at window grid point (2, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="window.T[3,5]" valueReference="10046" description="Temperature at window grid point (3, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="window.T[4,5]" valueReference="10047" description="Temperature at window grid point (4, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="window.T[5,5]" valueReference="10048" description="Temperature at window grid point (5, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="window.T[6,5]" valueReference="10049" description="Temperature at window grid point (6, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="window.T[7,5]" valueReference="10050" description="Temperature at window grid point (7, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="window.T[8,5]" valueReference="10051" description="Temperature at window grid point (8, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="window.T[9,5]" valueReference="10052" description="Temperature at window grid point (9, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="window.T[10,5]" valueReference="10053" description="Temperature at window grid point (10, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="window.T[11,5]" valueReference="10054" description="Temperature at window grid point (11, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="window.T[1,6]" valueReference="10055" description="Temperature at window grid point (1, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="window.T[2,6]" valueReference="10056" description="Temperature at window grid point (2, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="window.T[3,6]" valueReference="10057" description="Temperature at window grid point (3, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="window.T[4,6]" valueReference="10058" description="Temperature at window grid point (4, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="window.T[5,6]" valueReference="10059" description="Temperature at window grid point (5, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="window.T[6,6]" valueReference="10060" description="Temperature at window grid point (6, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="window.T[7,6]" valueReference="10061" description="Temperature at window grid point (7, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="window.T[8,6]" valueReference="10062" description="Temperature at window grid point (8, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="window.T[9,6]" valueReference="10063" description="Temperature at window grid point (9, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="window.T[10,6]" valueReference="10064" description="Temperature at window grid point (10, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="window.T[11,6]" valueReference="10065" description="Temperature at window grid point (11, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="window.T[1,7]" valueReference="10066" description="Temperature at window grid point (1, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="window.T[2,7]" valueReference="10067" description="Temperature at window grid point (2, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="window.T[3,7]" valueReference="10068" description="Temperature at window grid point (3, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="window.T[4,7]" valueReference="10069" description="Temperature at window grid point (4, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="window.T[5,7]" valueReference="10070" description="Temperature at window grid point (5, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="window.T[6,7]" valueReference="10071" description="Temperature at window grid point (6, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="window.T[7,7]" valueReference="10072" description="Temperature at window grid point (7, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="window.T[8,7]" valueReference="10073" description="Temperature at window grid point (8, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="window.T[9,7]" valueReference="10074" description="Temperature at window grid point (9, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="window.T[10,7]" valueReference="10075" description="Temperature at window grid point (10, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="window.T[11,7]" valueReference="10076" description="Temperature at window grid point (11, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="window.T[1,8]" valueReference="10077" description="Temperature at window grid point (1, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="window.T[2,8]" valueReference="10078" description="Temperature at window grid point (2, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="window.T[3,8]" valueReference="10079" description="Temperature at window grid point (3, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="window.T[4,8]" valueReference="10080" description="Temperature at window grid point (4, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="window.T[5,8]" valueReference="10081" description="Temperature at window grid point (5, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="window.T[6,8]" valueReference="10082" description="Temperature at window grid point (6, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="window.T[7,8]" valueReference="10083" description="Temperature at window grid point (7, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="window.T[8,8]" valueReference="10084" description="Temperature at window grid point (8, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="window.T[9,8]" valueReference="10085" description="Temperature at window grid point (9, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="window.T[10,8]" valueReference="10086" description="Temperature at window grid point (10, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="window.T[11,8]" valueReference="10087" description="Temperature at window grid point (11, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="window.T[1,9]" valueReference="10088" description="Temperature at window grid point (1, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="window.T[2,9]" valueReference="10089" description="Temperature at window grid point (2, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="window.T[3,9]" valueReference="10090" description="Temperature at window grid point (3, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="window.T[4,9]" valueReference="10091" description="Temperature at window grid point (4, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="window.T[5,9]" valueReference="10092" description="Temperature at window grid point (5, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="window.T[6,9]" valueReference="10093" description="Temperature at window grid point (6, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="window.T[7,9]" valueReference="10094" description="Temperature at window grid point (7, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="window.T[8,9]" valueReference="10095" description="Temperature at window grid point (8, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="window.T[9,9]" valueReference="10096" description="Temperature at window grid point (9, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="window.T[10,9]" valueReference="10097" description="Temperature at window grid point (10, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="window.T[11,9]" valueReference="10098" description="Temperature at window grid point (11, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="window.T[1,10]" valueReference="10099" description="Temperature at window grid point (1, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="window.T[2,10]" valueReference="10100" description="Temperature at window grid point (2, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="window.T[3,10]" valueReference="10101" description="Temperature at window grid point (3, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="window.T[4,10]" valueReference="10102" description="Temperature at window grid point (4, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="window.T[5,10]" valueReference="10103" description="Temperature at window grid point (5, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="window.T[6,10]" valueReference="10104" description="Temperature at window grid point (6, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="window.T[7,10]" valueReference="10105" description="Temperature at window grid point (7, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="window.T[8,10]" valueReference="10106" description="Temperature at window grid point (8, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="window.T[9,10]" valueReference="10107" description="Temperature at window grid point (9, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="window.T[10,10]" valueReference="10108" description="Temperature at window grid point (10, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="window.T[11,10]" valueReference="10109" description="Temperature at window grid point (11, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="window.T[1,11]" valueReference="10110" description="Temperature at window grid point (1, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="window.T[2,11]" valueReference="10111" description="Temperature at window grid point (2, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="window.T[3,11]" valueReference="10112" description="Temperature at window grid point (3, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="window.T[4,11]" valueReference="10113" description="Temperature at window grid point (4, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="window.T[5,11]" valueReference="10114" description="Temperature at window grid point (5, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="window.T[6,11]" valueReference="10115" description="Temperature at window grid point (6, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="window.T[7,11]" valueReference="10116" description="Temperature at window grid point (7, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="window.T[8,11]" valueReference="10117" description="Temperature at window grid point (8, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="window.T[9,11]" valueReference="10118" description="Temperature at window grid point (9, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="window.T[10,11]" valueReference="10119" description="Temperature at window grid point (10, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="window.T[11,11]" valueReference="10120" description="Temperature at window grid point (11, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="window.T[1,12]" valueReference="10121" description="Temperature at window grid point (1, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="window.T[2,12]" valueReference="10122" description="Temperature at window grid point (2, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="window.T[3,12]" valueReference="10123" description="Temperature at window grid point (3, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="window.T[4,12]" valueReference="10124" description="Temperature at window grid point (4, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="window.T[5,12]" valueReference="10125" description="Temperature at window grid point (5, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="window.T[6,12]" valueReference="10126" description="Temperature at window grid point (6, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="window.T[7,12]" valueReference="10127" description="Temperature at window grid point (7, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="window.T[8,12]" valueReference="10128" description="Temperature at window grid point (8, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="window.T[9,12]" valueReference="10129" description="Temperature at window grid point (9, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="window.T[10,12]" valueReference="10130" description="Temperature at window grid point (10, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="window.T[11,12]" valueReference="10131" description="Temperature at window grid point (11, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="window.T[1,13]" valueReference="10132" description="Temperature at window grid point (1, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="window.T[2,13]" valueReference="10133" description="Temperature at window grid point (2, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="window.T[3,13]" valueReference="10134" description="Temperature at window grid point (3, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="window.T[4,13]" valueReference="10135" description="Temperature at window grid point (4, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="window.T[5,13]" valueReference="10136" description="Temperature at window grid point (5, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="window.T[6,13]" valueReference="10137" description="Temperature at window grid point (6, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="window.T[7,13]" valueReference="10138" description="Temperature at window grid point (7, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="window.T[8,13]" valueReference="10139" description="Temperature at window grid point (8, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="window.T[9,13]" valueReference="10140" description="Temperature at window grid point (9, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="window.T[10,13]" valueReference="10141" description="Temperature at window grid point (10, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="window.T[11,13]" valueReference="10142" description="Temperature at window grid point (11, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="window.T[1,14]" valueReference="10143" description="Temperature at window grid point (1, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="window.T[2,14]" valueReference="10144" description="Temperature at window grid point (2, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="window.T[3,14]" valueReference="10145" description="Temperature at window grid point (3, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="window.T[4,14]" valueReference="10146" description="Temperature at window grid point (4, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="window.T[5,14]" valueReference="10147" description="Temperature at window grid point (5, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="window.T[6,14]" valueReference="10148" description="Temperature at window grid point (6, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="window.T[7,14]" valueReference="10149" description="Temperature at window grid point (7, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="window.T[8,14]" valueReference="10150" description="Temperature at window grid point (8, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="window.T[9,14]" valueReference="10151" description="Temperature at window grid point (9, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="window.T[10,14]" valueReference="10152" description="Temperature at window grid point (10, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="window.T[11,14]" valueReference="10153" description="Temperature at window grid point (11, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="window.T[1,15]" valueReference="10154" description="Temperature at window grid point (1, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="window.T[2,15]" valueReference="10155" description="Temperature at window grid point (2, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="window.T[3,15]" valueReference="10156" description="Temperature at window grid point (3, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="window.T[4,15]" valueReference="10157" description="Temperature at window grid point (4, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="window.T[5,15]" valueReference="10158" description="Temperature at window grid point (5, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="window.T[6,15]" valueReference="10159" description="Temperature at window grid point (6, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="window.T[7,15]" valueReference="10160" description="Temperature at window grid point (7, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="window.T[8,15]" valueReference="10161" description="Temperature at window grid point (8, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="window.T[9,15]" valueReference="10162" description="Temperature at window grid point (9, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="window.T[10,15]" valueReference="10163" description="Temperature at window grid point (10, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="window.T[11,15]" valueReference="10164" description="Temperature at window grid point (11, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="window.T[1,16]" valueReference="10165" description="Temperature at window grid point (1, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="window.T[2,16]" valueReference="10166" description="Temperature at window grid point (2, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="window.T[3,16]" valueReference="10167" description="Temperature at window grid point (3, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="window.T[4,16]" valueReference="10168" description="Temperature at window grid point (4, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="window.T[5,16]" valueReference="10169" description="Temperature at window grid point (5, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="window.T[6,16]" valueReference="10170" description="Temperature at window grid point (6, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="window.T[7,16]" valueReference="10171" description="Temperature at window grid point (7, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="window.T[8,16]" valueReference="10172" description="Temperature at window grid point (8, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="window.T[9,16]" valueReference="10173" description="Temperature at window grid point (9, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="window.T[10,16]" valueReference="10174" description="Temperature at window grid point (10, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="window.T[11,16]" valueReference="10175" description="Temperature at window grid point (11, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="window.T[1,17]" valueReference="10176" description="Temperature at window grid point (1, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="window.T[2,17]" valueReference="10177" description="Temperature at window grid point (2, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="window.T[3,17]" valueReference="10178" description="Temperature at window grid point (3, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="window.T[4,17]" valueReference="10179" description="Temperature at window grid point (4, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="window.T[5,17]" valueReference="10180" description="Temperature at window grid point (5, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="window.T[6,17]" valueReference="10181" description="Temperature at window grid point (6, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="window.T[7,17]" valueReference="10182" description="Temperature at window grid point (7, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="window.T[8,17]" valueReference="10183" description="Temperature at window grid point (8, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="window.T[9,17]" valueReference="10184" description="Temperature at window grid point (9, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="window.T[10,17]" valueReference="10185" description="Temperature at window grid point (10, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="window.T[11,17]" valueReference="10186" description="Temperature at window grid point (11, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="window.T[1,18]" valueReference="10187" description="Temperature at window grid point (1, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="window.T[2,18]" valueReference="10188" description="Temperature at window grid point (2, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="window.T[3,18]" valueReference="10189" description="Temperature at window grid point (3, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="window.T[4,18]" valueReference="10190" description="Temperature at window grid point (4, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="window.T[5,18]" valueReference="10191" description="Temperature at window grid point (5, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="window.T[6,18]" valueReference="10192" description="Temperature at window grid point (6, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="window.T[7,18]" valueReference="10193" description="Temperature at window grid point (7, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="window.T[8,18]" valueReference="10194" description="Temperature at window grid point (8, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="window.T[9,18]" valueReference="10195" description="Temperature at window grid point (9, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="window.T[10,18]" valueReference="10196" description="Temperature at window grid point (10, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="window.T[11,18]" valueReference="10197" description="Temperature at window grid point (11, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="window.T[1,19]" valueReference="10198" description="Temperature at window grid point (1, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="window.T[2,19]" valueReference="10199" description="Temperature at window grid point (2, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="window.T[3,19]" valueReference="10200" description="Temperature at window grid point (3, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="window.T[4,19]" valueReference="10201" description="Temperature at window grid point (4, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="window.T[5,19]" valueReference="10202" description="Temperature at window grid point (5, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="window.T[6,19]" valueReference="10203" description="Temperature at window grid point (6, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="window.T[7,19]" valueReference="10204" description="Temperature at window grid point (7, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="window.T[8,19]" valueReference="10205" description="Temperature at window grid point (8, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="window.T[9,19]" valueReference="10206" description="Temperature at window grid point (9, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="window.T[10,19]" valueReference="10207" description="Temperature at window grid point (10, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="window.T[11,19]" valueReference="10208" description="Temperature at window grid point (11, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="window.T[1,20]" valueReference="10209" description="Temperature at window grid point (1, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="window.T[2,20]" valueReference="10210" description="Temperature at window grid point (2, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="window.T[3,20]" valueReference="10211" description="Temperature at window grid point (3, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="window.T[4,20]" valueReference="10212" description="Temperature at window grid point (4, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="window.T[5,20]" valueReference="10213" description="Temperature at window grid point (5, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="window.T[6,20]" valueReference="10214" description="Temperature at window grid point (6, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="window.T[7,20]" valueReference="10215" description="Temperature at window grid point (7, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="window.T[8,20]" valueReference="10216" description="Temperature at window grid point (8, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="window.T[9,20]" valueReference="10217" description="Temperature at window grid point (9, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="window.T[10,20]" valueReference="10218" description="Temperature at window grid point (10, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="window.T[11,20]" valueReference="10219" description="Temperature at window grid point (11, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="window.T[1,21]" valueReference="10220" description="Temperature at window grid point (1, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="window.T[2,21]" valueReference="10221" description="Temperature at window grid point (2, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="window.T[3,21]" valueReference="10222" description="Temperature at window grid point (3, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="window.T[4,21]" valueReference="10223" description="Temperature at window grid point (4, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="window.T[5,21]" valueReference="10224" description="Temperature at window grid point (5, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="window.T[6,21]" valueReference="10225" description="Temperature at window grid point (6, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="window.T[7,21]" valueReference="10226" description="Temperature at window grid point (7, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="window.T[8,21]" valueReference="10227" description="Temperature at window grid point (8, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="window.T[9,21]" valueReference="10228" description="Temperature at window grid point (9, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="window.T[10,21]" valueReference="10229" description="Temperature at window grid point (10, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="window.T[11,21]" valueReference="10230" description="Temperature at window grid point (11, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="window.u[1,1]" valueReference="20000" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="window.u[2,1]" valueReference="20001" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="window.u[3,1]" valueReference="20002" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="window.u[4,1]" valueReference="20003" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="window.u[5,1]" valueReference="20004" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="window.u[6,1]" valueReference="20005" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="window.u[7,1]" valueReference="20006" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="window.u[8,1]" valueReference="20007" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="window.u[9,1]" valueReference="20008" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="window.u[10,1]" valueReference="20009" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="window.u[11,1]" valueReference="20010" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="window.u[1,2]" valueReference="20011" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="window.u[2,2]" valueReference="20012" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="window.u[3,2]" valueReference="20013" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="window.u[4,2]" valueReference="20014" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="window.u[5,2]" valueReference="20015" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="window.u[6,2]" valueReference="20016" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="window.u[7,2]" valueReference="20017" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="window.u[8,2]" valueReference="20018" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="window.u[9,2]" valueReference="20019" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="window.u[10,2]" valueReference="20020" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="window.u[11,2]" valueReference="20021" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="window.u[1,3]" valueReference="20022" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="window.u[2,3]" valueReference="20023" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="window.u[3,3]" valueReference="20024" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="window.u[4,3]" valueReference="20025" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="window.u[5,3]" valueReference="20026" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="window.u[6,3]" valueReference="20027" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="window.u[7,3]" valueReference="20028" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="window.u[8,3]" valueReference="20029" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="window.u[9,3]" valueReference="20030" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="window.u[10,3]" valueReference="20031" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="window.u[11,3]" valueReference="20032" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="window.u[1,4]" valueReference="20033" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="window.u[2,4]" valueReference="20034" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="window.u[3,4]" valueReference="20035" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="window.u[4,4]" valueReference="20036" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="window.u[5,4]" valueReference="20037" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="window.u[6,4]" valueReference="20038" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="window.u[7,4]" valueReference="20039" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="window.u[8,4]" valueReference="20040" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="window.u[9,4]" valueReference="20041" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="window.u[10,4]" valueReference="20042" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="window.u[11,4]" valueReference="20043" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="window.u[1,5]" valueReference="20044" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="window.u[2,5]" valueReference="20045" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="window.u[3,5]" valueReference="20046" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="window.u[4,5]" valueReference="20047" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="window.u[5,5]" valueReference="20048" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="window.u[6,5]" valueReference="20049" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="window.u[7,5]" valueReference="20050" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="window.u[8,5]" valueReference="20051" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="window.u[9,5]" valueReference="20052" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="window.u[10,5]" valueReference="20053" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="window.u[11,5]" valueReference="20054" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="window.u[1,6]" valueReference="20055" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="window.u[2,6]" valueReference="20056" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="window.u[3,6]" valueReference="20057" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="window.u[4,6]" valueReference="20058" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="window.u[5,6]" valueReference="20059" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="window.u[6,6]" valueReference="20060" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="window.u[7,6]" valueReference="20061" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="window.u[8,6]" valueReference="20062" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="window.u[9,6]" valueReference="20063" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="window.u[10,6]" valueReference="20064" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="window.u[11,6]" valueReference="20065" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="window.u[1,7]" valueReference="20066" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="window.u[2,7]" valueReference="20067" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="window.u[3,7]" valueReference="20068" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="window.u[4,7]" valueReference="20069" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="window.u[5,7]" valueReference="20070" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="window.u[6,7]" valueReference="20071" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="window.u[7,7]" valueReference="20072" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="window.u[8,7]" valueReference="20073" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="window.u[9,7]" valueReference="20074" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="window.u[10,7]" valueReference="20075" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="window.u[11,7]" valueReference="20076" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="window.u[1,8]" valueReference="20077" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="window.u[2,8]" valueReference="20078" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="window.u[3,8]" valueReference="20079" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="window.u[4,8]" valueReference="20080" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="window.u[5,8]" valueReference="20081" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="window.u[6,8]" valueReference="20082" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="window.u[7,8]" valueReference="20083" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="window.u[8,8]" valueReference="20084" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="window.u[9,8]" valueReference="20085" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="window.u[10,8]" valueReference="20086" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="window.u[11,8]" valueReference="20087" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="window.u[1,9]" valueReference="20088" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="window.u[2,9]" valueReference="20089" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 452 -->
    <ScalarVariable name="window.u[3,9]" valueReference="20090" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 453 -->
    <ScalarVariable name="window.u[4,9]" valueReference="20091" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 454 -->
    <ScalarVariable name="window.u[5,9]" valueReference="20092" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 455 -->
    <ScalarVariable name="window.u[6,9]" valueReference="20093" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 456 -->
    <ScalarVariable name="window.u[7,9]" valueReference="20094" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 457 -->
    <ScalarVariable name="window.u[8,9]" valueReference="20095" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 458 -->
    <ScalarVariable name="window.u[9,9]" valueReference="20096" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 459 -->
    <ScalarVariable name="window.u[10,9]" valueReference="20097" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 460 -->
    <ScalarVariable name="window.u[11,9]" valueReference="20098" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 461 -->
    <ScalarVariable name="window.u[1,10]" valueReference="20099" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 462 -->
    <ScalarVariable name="window.u[2,10]" valueReference="20100" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 463 -->
    <ScalarVariable name="window.u[3,10]" valueReference="20101" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 464 -->
    <ScalarVariable name="window.u[4,10]" valueReference="20102" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 465 -->
    <ScalarVariable name="window.u[5,10]" valueReference="20103" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 466 -->
    <ScalarVariable name="window.u[6,10]" valueReference="20104" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 467 -->
    <ScalarVariable name="window.u[7,10]" valueReference="20105" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 468 -->
    <ScalarVariable name="window.u[8,10]" valueReference="20106" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 469 -->
    <ScalarVariable name="window.u[9,10]" valueReference="20107" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 470 -->
    <ScalarVariable name="window.u[10,10]" valueReference="20108" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 471 -->
    <ScalarVariable name="window.u[11,10]" valueReference="20109" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 472 -->
    <ScalarVariable name="window.u[1,11]" valueReference="20110" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 473 -->
    <ScalarVariable name="window.u[2,11]" valueReference="20111" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 474 -->
    <ScalarVariable name="window.u[3,11]" valueReference="20112" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 475 -->
    <ScalarVariable name="window.u[4,11]" valueReference="20113" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 476 -->
    <ScalarVariable name="window.u[5,11]" valueReference="20114" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 477 -->
    <ScalarVariable name="window.u[6,11]" valueReference="20115" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 478 -->
    <ScalarVariable name="window.u[7,11]" valueReference="20116" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 479 -->
    <ScalarVariable name="window.u[8,11]" valueReference="20117" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="window.u[9,11]" valueReference="20118" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="window.u[10,11]" valueReference="20119" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="window.u[11,11]" valueReference="20120" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="window.u[1,12]" valueReference="20121" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="window.u[2,12]" valueReference="20122" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="window.u[3,12]" valueReference="20123" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="window.u[4,12]" valueReference="20124" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="window.u[5,12]" valueReference="20125" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="window.u[6,12]" valueReference="20126" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="window.u[7,12]" valueReference="20127" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="window.u[8,12]" valueReference="20128" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="window.u[9,12]" valueReference="20129" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="window.u[10,12]" valueReference="20130" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="window.u[11,12]" valueReference="20131" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="window.u[1,13]" valueReference="20132" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="window.u[2,13]" valueReference="20133" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="window.u[3,13]" valueReference="20134" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="window.u[4,13]" valueReference="20135" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="window.u[5,13]" valueReference="20136" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="window.u[6,13]" valueReference="20137" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="window.u[7,13]" valueReference="20138" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="window.u[8,13]" valueReference="20139" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="window.u[9,13]" valueReference="20140" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="window.u[10,13]" valueReference="20141" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="window.u[11,13]" valueReference="20142" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="window.u[1,14]" valueReference="20143" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 506 -->
    <ScalarVariable name="window.u[2,14]" valueReference="20144" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 507 -->
    <ScalarVariable name="window.u[3,14]" valueReference="20145" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 508 -->
    <ScalarVariable name="window.u[4,14]" valueReference="20146" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 509 -->
    <ScalarVariable name="window.u[5,14]" valueReference="20147" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 510 -->
    <ScalarVariable name="window.u[6,14]" valueReference="20148" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 511 -->
    <ScalarVariable name="window.u[7,14]" valueReference="20149" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 512 -->
    <ScalarVariable name="window.u[8,14]" valueReference="20150" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 513 -->
    <ScalarVariable name="window.u[9,14]" valueReference="20151" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 514 -->
    <ScalarVariable name="window.u[10,14]" valueReference="20152" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 515 -->
    <ScalarVariable name="window.u[11,14]" valueReference="20153" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 516 -->
    <ScalarVariable name="window.u[1,15]" valueReference="20154" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 517 -->
    <ScalarVariable name="window.u[2,15]" valueReference="20155" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 518 -->
    <ScalarVariable name="window.u[3,15]" valueReference="20156" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 519 -->
    <ScalarVariable name="window.u[4,15]" valueReference="20157" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 520 -->
    <ScalarVariable name="window.u[5,15]" valueReference="20158" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 521 -->
    <ScalarVariable name="window.u[6,15]" valueReference="20159" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 522 -->
    <ScalarVariable name="window.u[7,15]" valueReference="20160" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 523 -->
    <ScalarVariable name="window.u[8,15]" valueReference="20161" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 524 -->
    <ScalarVariable name="window.u[9,15]" valueReference="20162" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 525 -->
    <ScalarVariable name="window.u[10,15]" valueReference="20163" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 526 -->
    <ScalarVariable name="window.u[11,15]" valueReference="20164" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 527 -->
    <ScalarVariable name="window.u[1,16]" valueReference="20165" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 528 -->
    <ScalarVariable name="window.u[2,16]" valueReference="20166" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 529 -->
    <ScalarVariable name="window.u[3,16]" valueReference="20167" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 530 -->
    <ScalarVariable name="window.u[4,16]" valueReference="20168" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 531 -->
    <ScalarVariable name="window.u[5,16]" valueReference="20169" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 532 -->
    <ScalarVariable name="window.u[6,16]" valueReference="20170" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 533 -->
    <ScalarVariable name="window.u[7,16]" valueReference="20171" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 534 -->
    <ScalarVariable name="window.u[8,16]" valueReference="20172" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 535 -->
    <ScalarVariable name="window.u[9,16]" valueReference="20173" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 536 -->
    <ScalarVariable name="window.u[10,16]" valueReference="20174" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 537 -->
    <ScalarVariable name="window.u[11,16]" valueReference="20175" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 538 -->
    <ScalarVariable name="window.u[1,17]" valueReference="20176" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 539 -->
    <ScalarVariable name="window.u[2,17]" valueReference="20177" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 540 -->
    <ScalarVariable name="window.u[3,17]" valueReference="20178" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 541 -->
    <ScalarVariable name="window.u[4,17]" valueReference="20179" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 542 -->
    <ScalarVariable name="window.u[5,17]" valueReference="20180" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 543 -->
    <ScalarVariable name="window.u[6,17]" valueReference="20181" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 544 -->
    <ScalarVariable name="window.u[7,17]" valueReference="20182" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 545 -->
    <ScalarVariable name="window.u[8,17]" valueReference="20183" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 546 -->
    <ScalarVariable name="window.u[9,17]" valueReference="20184" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 547 -->
    <ScalarVariable name="window.u[10,17]" valueReference="20185" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 548 -->
    <ScalarVariable name="window.u[11,17]" valueReference="20186" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 549 -->
    <ScalarVariable name="window.u[1,18]" valueReference="20187" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 550 -->
    <ScalarVariable name="window.u[2,18]" valueReference="20188" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 551 -->
    <ScalarVariable name="window.u[3,18]" valueReference="20189" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 552 -->
    <ScalarVariable name="window.u[4,18]" valueReference="20190" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 553 -->
    <ScalarVariable name="window.u[5,18]" valueReference="20191" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 554 -->
    <ScalarVariable name="window.u[6,18]" valueReference="20192" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 555 -->
    <ScalarVariable name="window.u[7,18]" valueReference="20193" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 556 -->
    <ScalarVariable name="window.u[8,18]" valueReference="20194" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 557 -->
    <ScalarVariable name="window.u[9,18]" valueReference="20195" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 558 -->
    <ScalarVariable name="window.u[10,18]" valueReference="20196" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 559 -->
    <ScalarVariable name="window.u[11,18]" valueReference="20197" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 560 -->
    <ScalarVariable name="window.u[1,19]" valueReference="20198" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 561 -->
    <ScalarVariable name="window.u[2,19]" valueReference="20199" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 562 -->
    <ScalarVariable name="window.u[3,19]" valueReference="20200" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 563 -->
    <ScalarVariable name="window.u[4,19]" valueReference="20201" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 564 -->
    <ScalarVariable name="window.u[5,19]" valueReference="20202" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 565 -->
    <ScalarVariable name="window.u[6,19]" valueReference="20203" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 566 -->
    <ScalarVariable name="window.u[7,19]" valueReference="20204" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 567 -->
    <ScalarVariable name="window.u[8,19]" valueReference="20205" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 568 -->
    <ScalarVariable name="window.u[9,19]" valueReference="20206" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 569 -->
    <ScalarVariable name="window.u[10,19]" valueReference="20207" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 570 -->
    <ScalarVariable name="window.u[11,19]" valueReference="20208" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 571 -->
    <ScalarVariable name="window.u[1,20]" valueReference="20209" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 572 -->
    <ScalarVariable name="window.u[2,20]" valueReference="20210" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 573 -->
    <ScalarVariable name="window.u[3,20]" valueReference="20211" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 574 -->
    <ScalarVariable name="window.u[4,20]" valueReference="20212" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 575 -->
    <ScalarVariable name="window.u[5,20]" valueReference="20213" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 576 -->
    <ScalarVariable name="window.u[6,20]" valueReference="20214" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 577 -->
    <ScalarVariable name="window.u[7,20]" valueReference="20215" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 578 -->
    <ScalarVariable name="window.u[8,20]" valueReference="20216" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 579 -->
    <ScalarVariable name="window.u[9,20]" valueReference="20217" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 580 -->
    <ScalarVariable name="window.u[10,20]" valueReference="20218" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 581 -->
    <ScalarVariable name="window.u[11,20]" valueReference="20219" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 582 -->
    <ScalarVariable name="window.u[1,21]" valueReference="20220" description="Superficial liquid velocity along x (zero without flow) at window grid point (1, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 583 -->
    <ScalarVariable name="window.u[2,21]" valueReference="20221" description="Superficial liquid velocity along x (zero without flow) at window grid point (2, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 584 -->
    <ScalarVariable name="window.u[3,21]" valueReference="20222" description="Superficial liquid velocity along x (zero without flow) at window grid point (3, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 585 -->
    <ScalarVariable name="window.u[4,21]" valueReference="20223" description="Superficial liquid velocity along x (zero without flow) at window grid point (4, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 586 -->
    <ScalarVariable name="window.u[5,21]" valueReference="20224" description="Superficial liquid velocity along x (zero without flow) at window grid point (5, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 587 -->
    <ScalarVariable name="window.u[6,21]" valueReference="20225" description="Superficial liquid velocity along x (zero without flow) at window grid point (6, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 588 -->
    <ScalarVariable name="window.u[7,21]" valueReference="20226" description="Superficial liquid velocity along x (zero without flow) at window grid point (7, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 589 -->
    <ScalarVariable name="window.u[8,21]" valueReference="20227" description="Superficial liquid velocity along x (zero without flow) at window grid point (8, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 590 -->
    <ScalarVariable name="window.u[9,21]" valueReference="20228" description="Superficial liquid velocity along x (zero without flow) at window grid point (9, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 591 -->
    <ScalarVariable name="window.u[10,21]" valueReference="20229" description="Superficial liquid velocity along x (zero without flow) at window grid point (10, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 592 -->
    <ScalarVariable name="window.u[11,21]" valueReference="20230" description="Superficial liquid velocity along x (zero without flow) at window grid point (11, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 593 -->
    <ScalarVariable name="window.v[1,1]" valueReference="30000" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 594 -->
    <ScalarVariable name="window.v[2,1]" valueReference="30001" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 595 -->
    <ScalarVariable name="window.v[3,1]" valueReference="30002" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 596 -->
    <ScalarVariable name="window.v[4,1]" valueReference="30003" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 597 -->
    <ScalarVariable name="window.v[5,1]" valueReference="30004" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 598 -->
    <ScalarVariable name="window.v[6,1]" valueReference="30005" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 599 -->
    <ScalarVariable name="window.v[7,1]" valueReference="30006" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 600 -->
    <ScalarVariable name="window.v[8,1]" valueReference="30007" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 601 -->
    <ScalarVariable name="window.v[9,1]" valueReference="30008" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 602 -->
    <ScalarVariable name="window.v[10,1]" valueReference="30009" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 603 -->
    <ScalarVariable name="window.v[11,1]" valueReference="30010" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 604 -->
    <ScalarVariable name="window.v[1,2]" valueReference="30011" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 605 -->
    <ScalarVariable name="window.v[2,2]" valueReference="30012" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 606 -->
    <ScalarVariable name="window.v[3,2]" valueReference="30013" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 607 -->
    <ScalarVariable name="window.v[4,2]" valueReference="30014" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 608 -->
    <ScalarVariable name="window.v[5,2]" valueReference="30015" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 609 -->
    <ScalarVariable name="window.v[6,2]" valueReference="30016" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 610 -->
    <ScalarVariable name="window.v[7,2]" valueReference="30017" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 611 -->
    <ScalarVariable name="window.v[8,2]" valueReference="30018" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 612 -->
    <ScalarVariable name="window.v[9,2]" valueReference="30019" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 613 -->
    <ScalarVariable name="window.v[10,2]" valueReference="30020" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 614 -->
    <ScalarVariable name="window.v[11,2]" valueReference="30021" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 615 -->
    <ScalarVariable name="window.v[1,3]" valueReference="30022" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 616 -->
    <ScalarVariable name="window.v[2,3]" valueReference="30023" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 617 -->
    <ScalarVariable name="window.v[3,3]" valueReference="30024" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 618 -->
    <ScalarVariable name="window.v[4,3]" valueReference="30025" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 619 -->
    <ScalarVariable name="window.v[5,3]" valueReference="30026" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 620 -->
    <ScalarVariable name="window.v[6,3]" valueReference="30027" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 621 -->
    <ScalarVariable name="window.v[7,3]" valueReference="30028" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 622 -->
    <ScalarVariable name="window.v[8,3]" valueReference="30029" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 623 -->
    <ScalarVariable name="window.v[9,3]" valueReference="30030" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 624 -->
    <ScalarVariable name="window.v[10,3]" valueReference="30031" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 625 -->
    <ScalarVariable name="window.v[11,3]" valueReference="30032" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 626 -->
    <ScalarVariable name="window.v[1,4]" valueReference="30033" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 627 -->
    <ScalarVariable name="window.v[2,4]" valueReference="30034" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 628 -->
    <ScalarVariable name="window.v[3,4]" valueReference="30035" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 629 -->
    <ScalarVariable name="window.v[4,4]" valueReference="30036" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 630 -->
    <ScalarVariable name="window.v[5,4]" valueReference="30037" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 631 -->
    <ScalarVariable name="window.v[6,4]" valueReference="30038" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 632 -->
    <ScalarVariable name="window.v[7,4]" valueReference="30039" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 633 -->
    <ScalarVariable name="window.v[8,4]" valueReference="30040" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 634 -->
    <ScalarVariable name="window.v[9,4]" valueReference="30041" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 635 -->
    <ScalarVariable name="window.v[10,4]" valueReference="30042" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 636 -->
    <ScalarVariable name="window.v[11,4]" valueReference="30043" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 637 -->
    <ScalarVariable name="window.v[1,5]" valueReference="30044" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 638 -->
    <ScalarVariable name="window.v[2,5]" valueReference="30045" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 639 -->
    <ScalarVariable name="window.v[3,5]" valueReference="30046" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 640 -->
    <ScalarVariable name="window.v[4,5]" valueReference="30047" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 641 -->
    <ScalarVariable name="window.v[5,5]" valueReference="30048" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 642 -->
    <ScalarVariable name="window.v[6,5]" valueReference="30049" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 643 -->
    <ScalarVariable name="window.v[7,5]" valueReference="30050" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 644 -->
    <ScalarVariable name="window.v[8,5]" valueReference="30051" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 645 -->
    <ScalarVariable name="window.v[9,5]" valueReference="30052" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 646 -->
    <ScalarVariable name="window.v[10,5]" valueReference="30053" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 647 -->
    <ScalarVariable name="window.v[11,5]" valueReference="30054" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 648 -->
    <ScalarVariable name="window.v[1,6]" valueReference="30055" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 649 -->
    <ScalarVariable name="window.v[2,6]" valueReference="30056" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 650 -->
    <ScalarVariable name="window.v[3,6]" valueReference="30057" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 651 -->
    <ScalarVariable name="window.v[4,6]" valueReference="30058" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 652 -->
    <ScalarVariable name="window.v[5,6]" valueReference="30059" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 653 -->
    <ScalarVariable name="window.v[6,6]" valueReference="30060" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 654 -->
    <ScalarVariable name="window.v[7,6]" valueReference="30061" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 655 -->
    <ScalarVariable name="window.v[8,6]" valueReference="30062" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 656 -->
    <ScalarVariable name="window.v[9,6]" valueReference="30063" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 657 -->
    <ScalarVariable name="window.v[10,6]" valueReference="30064" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 658 -->
    <ScalarVariable name="window.v[11,6]" valueReference="30065" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 659 -->
    <ScalarVariable name="window.v[1,7]" valueReference="30066" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 660 -->
    <ScalarVariable name="window.v[2,7]" valueReference="30067" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 661 -->
    <ScalarVariable name="window.v[3,7]" valueReference="30068" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 662 -->
    <ScalarVariable name="window.v[4,7]" valueReference="30069" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 663 -->
    <ScalarVariable name="window.v[5,7]" valueReference="30070" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 664 -->
    <ScalarVariable name="window.v[6,7]" valueReference="30071" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 665 -->
    <ScalarVariable name="window.v[7,7]" valueReference="30072" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 666 -->
    <ScalarVariable name="window.v[8,7]" valueReference="30073" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 667 -->
    <ScalarVariable name="window.v[9,7]" valueReference="30074" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 668 -->
    <ScalarVariable name="window.v[10,7]" valueReference="30075" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 669 -->
    <ScalarVariable name="window.v[11,7]" valueReference="30076" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 670 -->
    <ScalarVariable name="window.v[1,8]" valueReference="30077" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 671 -->
    <ScalarVariable name="window.v[2,8]" valueReference="30078" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 672 -->
    <ScalarVariable name="window.v[3,8]" valueReference="30079" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 673 -->
    <ScalarVariable name="window.v[4,8]" valueReference="30080" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 674 -->
    <ScalarVariable name="window.v[5,8]" valueReference="30081" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 675 -->
    <ScalarVariable name="window.v[6,8]" valueReference="30082" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 676 -->
    <ScalarVariable name="window.v[7,8]" valueReference="30083" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 677 -->
    <ScalarVariable name="window.v[8,8]" valueReference="30084" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 678 -->
    <ScalarVariable name="window.v[9,8]" valueReference="30085" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 679 -->
    <ScalarVariable name="window.v[10,8]" valueReference="30086" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 680 -->
    <ScalarVariable name="window.v[11,8]" valueReference="30087" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 681 -->
    <ScalarVariable name="window.v[1,9]" valueReference="30088" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 682 -->
    <ScalarVariable name="window.v[2,9]" valueReference="30089" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 683 -->
    <ScalarVariable name="window.v[3,9]" valueReference="30090" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 684 -->
    <ScalarVariable name="window.v[4,9]" valueReference="30091" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 685 -->
    <ScalarVariable name="window.v[5,9]" valueReference="30092" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 686 -->
    <ScalarVariable name="window.v[6,9]" valueReference="30093" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 687 -->
    <ScalarVariable name="window.v[7,9]" valueReference="30094" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 688 -->
    <ScalarVariable name="window.v[8,9]" valueReference="30095" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 689 -->
    <ScalarVariable name="window.v[9,9]" valueReference="30096" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 690 -->
    <ScalarVariable name="window.v[10,9]" valueReference="30097" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 691 -->
    <ScalarVariable name="window.v[11,9]" valueReference="30098" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 692 -->
    <ScalarVariable name="window.v[1,10]" valueReference="30099" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 693 -->
    <ScalarVariable name="window.v[2,10]" valueReference="30100" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 694 -->
    <ScalarVariable name="window.v[3,10]" valueReference="30101" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 695 -->
    <ScalarVariable name="window.v[4,10]" valueReference="30102" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 696 -->
    <ScalarVariable name="window.v[5,10]" valueReference="30103" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 697 -->
    <ScalarVariable name="window.v[6,10]" valueReference="30104" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 698 -->
    <ScalarVariable name="window.v[7,10]" valueReference="30105" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 699 -->
    <ScalarVariable name="window.v[8,10]" valueReference="30106" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 700 -->
    <ScalarVariable name="window.v[9,10]" valueReference="30107" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 701 -->
    <ScalarVariable name="window.v[10,10]" valueReference="30108" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 702 -->
    <ScalarVariable name="window.v[11,10]" valueReference="30109" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 703 -->
    <ScalarVariable name="window.v[1,11]" valueReference="30110" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 704 -->
    <ScalarVariable name="window.v[2,11]" valueReference="30111" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 705 -->
    <ScalarVariable name="window.v[3,11]" valueReference="30112" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 706 -->
    <ScalarVariable name="window.v[4,11]" valueReference="30113" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 707 -->
    <ScalarVariable name="window.v[5,11]" valueReference="30114" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 708 -->
    <ScalarVariable name="window.v[6,11]" valueReference="30115" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 709 -->
    <ScalarVariable name="window.v[7,11]" valueReference="30116" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 710 -->
    <ScalarVariable name="window.v[8,11]" valueReference="30117" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 711 -->
    <ScalarVariable name="window.v[9,11]" valueReference="30118" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 712 -->
    <ScalarVariable name="window.v[10,11]" valueReference="30119" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 713 -->
    <ScalarVariable name="window.v[11,11]" valueReference="30120" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 714 -->
    <ScalarVariable name="window.v[1,12]" valueReference="30121" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 715 -->
    <ScalarVariable name="window.v[2,12]" valueReference="30122" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 716 -->
    <ScalarVariable name="window.v[3,12]" valueReference="30123" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 717 -->
    <ScalarVariable name="window.v[4,12]" valueReference="30124" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 718 -->
    <ScalarVariable name="window.v[5,12]" valueReference="30125" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 719 -->
    <ScalarVariable name="window.v[6,12]" valueReference="30126" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 720 -->
    <ScalarVariable name="window.v[7,12]" valueReference="30127" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 721 -->
    <ScalarVariable name="window.v[8,12]" valueReference="30128" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 722 -->
    <ScalarVariable name="window.v[9,12]" valueReference="30129" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 723 -->
    <ScalarVariable name="window.v[10,12]" valueReference="30130" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 724 -->
    <ScalarVariable name="window.v[11,12]" valueReference="30131" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 725 -->
    <ScalarVariable name="window.v[1,13]" valueReference="30132" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 726 -->
    <ScalarVariable name="window.v[2,13]" valueReference="30133" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 727 -->
    <ScalarVariable name="window.v[3,13]" valueReference="30134" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 728 -->
    <ScalarVariable name="window.v[4,13]" valueReference="30135" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 729 -->
    <ScalarVariable name="window.v[5,13]" valueReference="30136" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 730 -->
    <ScalarVariable name="window.v[6,13]" valueReference="30137" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 731 -->
    <ScalarVariable name="window.v[7,13]" valueReference="30138" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 732 -->
    <ScalarVariable name="window.v[8,13]" valueReference="30139" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 733 -->
    <ScalarVariable name="window.v[9,13]" valueReference="30140" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 734 -->
    <ScalarVariable name="window.v[10,13]" valueReference="30141" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 735 -->
    <ScalarVariable name="window.v[11,13]" valueReference="30142" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 736 -->
    <ScalarVariable name="window.v[1,14]" valueReference="30143" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 737 -->
    <ScalarVariable name="window.v[2,14]" valueReference="30144" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 738 -->
    <ScalarVariable name="window.v[3,14]" valueReference="30145" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 739 -->
    <ScalarVariable name="window.v[4,14]" valueReference="30146" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 740 -->
    <ScalarVariable name="window.v[5,14]" valueReference="30147" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 741 -->
    <ScalarVariable name="window.v[6,14]" valueReference="30148" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 742 -->
    <ScalarVariable name="window.v[7,14]" valueReference="30149" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 743 -->
    <ScalarVariable name="window.v[8,14]" valueReference="30150" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 744 -->
    <ScalarVariable name="window.v[9,14]" valueReference="30151" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 745 -->
    <ScalarVariable name="window.v[10,14]" valueReference="30152" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 746 -->
    <ScalarVariable name="window.v[11,14]" valueReference="30153" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 747 -->
    <ScalarVariable name="window.v[1,15]" valueReference="30154" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 748 -->
    <ScalarVariable name="window.v[2,15]" valueReference="30155" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 749 -->
    <ScalarVariable name="window.v[3,15]" valueReference="30156" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 750 -->
    <ScalarVariable name="window.v[4,15]" valueReference="30157" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 751 -->
    <ScalarVariable name="window.v[5,15]" valueReference="30158" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 752 -->
    <ScalarVariable name="window.v[6,15]" valueReference="30159" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 753 -->
    <ScalarVariable name="window.v[7,15]" valueReference="30160" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 754 -->
    <ScalarVariable name="window.v[8,15]" valueReference="30161" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 755 -->
    <ScalarVariable name="window.v[9,15]" valueReference="30162" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 756 -->
    <ScalarVariable name="window.v[10,15]" valueReference="30163" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 757 -->
    <ScalarVariable name="window.v[11,15]" valueReference="30164" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 758 -->
    <ScalarVariable name="window.v[1,16]" valueReference="30165" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 759 -->
    <ScalarVariable name="window.v[2,16]" valueReference="30166" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 760 -->
    <ScalarVariable name="window.v[3,16]" valueReference="30167" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 761 -->
    <ScalarVariable name="window.v[4,16]" valueReference="30168" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 762 -->
    <ScalarVariable name="window.v[5,16]" valueReference="30169" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 763 -->
    <ScalarVariable name="window.v[6,16]" valueReference="30170" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 764 -->
    <ScalarVariable name="window.v[7,16]" valueReference="30171" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 765 -->
    <ScalarVariable name="window.v[8,16]" valueReference="30172" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 766 -->
    <ScalarVariable name="window.v[9,16]" valueReference="30173" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 767 -->
    <ScalarVariable name="window.v[10,16]" valueReference="30174" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 768 -->
    <ScalarVariable name="window.v[11,16]" valueReference="30175" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 769 -->
    <ScalarVariable name="window.v[1,17]" valueReference="30176" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 770 -->
    <ScalarVariable name="window.v[2,17]" valueReference="30177" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 771 -->
    <ScalarVariable name="window.v[3,17]" valueReference="30178" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 772 -->
    <ScalarVariable name="window.v[4,17]" valueReference="30179" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 773 -->
    <ScalarVariable name="window.v[5,17]" valueReference="30180" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 774 -->
    <ScalarVariable name="window.v[6,17]" valueReference="30181" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 775 -->
    <ScalarVariable name="window.v[7,17]" valueReference="30182" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 776 -->
    <ScalarVariable name="window.v[8,17]" valueReference="30183" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 777 -->
    <ScalarVariable name="window.v[9,17]" valueReference="30184" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 778 -->
    <ScalarVariable name="window.v[10,17]" valueReference="30185" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 779 -->
    <ScalarVariable name="window.v[11,17]" valueReference="30186" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 780 -->
    <ScalarVariable name="window.v[1,18]" valueReference="30187" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 781 -->
    <ScalarVariable name="window.v[2,18]" valueReference="30188" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 782 -->
    <ScalarVariable name="window.v[3,18]" valueReference="30189" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 783 -->
    <ScalarVariable name="window.v[4,18]" valueReference="30190" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 784 -->
    <ScalarVariable name="window.v[5,18]" valueReference="30191" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 785 -->
    <ScalarVariable name="window.v[6,18]" valueReference="30192" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 786 -->
    <ScalarVariable name="window.v[7,18]" valueReference="30193" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 787 -->
    <ScalarVariable name="window.v[8,18]" valueReference="30194" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 788 -->
    <ScalarVariable name="window.v[9,18]" valueReference="30195" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 789 -->
    <ScalarVariable name="window.v[10,18]" valueReference="30196" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 790 -->
    <ScalarVariable name="window.v[11,18]" valueReference="30197" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 791 -->
    <ScalarVariable name="window.v[1,19]" valueReference="30198" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 792 -->
    <ScalarVariable name="window.v[2,19]" valueReference="30199" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 793 -->
    <ScalarVariable name="window.v[3,19]" valueReference="30200" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 794 -->
    <ScalarVariable name="window.v[4,19]" valueReference="30201" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 795 -->
    <ScalarVariable name="window.v[5,19]" valueReference="30202" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 796 -->
    <ScalarVariable name="window.v[6,19]" valueReference="30203" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 797 -->
    <ScalarVariable name="window.v[7,19]" valueReference="30204" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 798 -->
    <ScalarVariable name="window.v[8,19]" valueReference="30205" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 799 -->
    <ScalarVariable name="window.v[9,19]" valueReference="30206" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 800 -->
    <ScalarVariable name="window.v[10,19]" valueReference="30207" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 801 -->
    <ScalarVariable name="window.v[11,19]" valueReference="30208" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 802 -->
    <ScalarVariable name="window.v[1,20]" valueReference="30209" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 803 -->
    <ScalarVariable name="window.v[2,20]" valueReference="30210" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 804 -->
    <ScalarVariable name="window.v[3,20]" valueReference="30211" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 805 -->
    <ScalarVariable name="window.v[4,20]" valueReference="30212" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 806 -->
    <ScalarVariable name="window.v[5,20]" valueReference="30213" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 807 -->
    <ScalarVariable name="window.v[6,20]" valueReference="30214" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 808 -->
    <ScalarVariable name="window.v[7,20]" valueReference="30215" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 809 -->
    <ScalarVariable name="window.v[8,20]" valueReference="30216" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 810 -->
    <ScalarVariable name="window.v[9,20]" valueReference="30217" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 811 -->
    <ScalarVariable name="window.v[10,20]" valueReference="30218" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 812 -->
    <ScalarVariable name="window.v[11,20]" valueReference="30219" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 813 -->
    <ScalarVariable name="window.v[1,21]" valueReference="30220" description="Superficial liquid velocity along y (zero without flow) at window grid point (1, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 814 -->
    <ScalarVariable name="window.v[2,21]" valueReference="30221" description="Superficial liquid velocity along y (zero without flow) at window grid point (2, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 815 -->
    <ScalarVariable name="window.v[3,21]" valueReference="30222" description="Superficial liquid velocity along y (zero without flow) at window grid point (3, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 816 -->
    <ScalarVariable name="window.v[4,21]" valueReference="30223" description="Superficial liquid velocity along y (zero without flow) at window grid point (4, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 817 -->
    <ScalarVariable name="window.v[5,21]" valueReference="30224" description="Superficial liquid velocity along y (zero without flow) at window grid point (5, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 818 -->
    <ScalarVariable name="window.v[6,21]" valueReference="30225" description="Superficial liquid velocity along y (zero without flow) at window grid point (6, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 819 -->
    <ScalarVariable name="window.v[7,21]" valueReference="30226" description="Superficial liquid velocity along y (zero without flow) at window grid point (7, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 820 -->
    <ScalarVariable name="window.v[8,21]" valueReference="30227" description="Superficial liquid velocity along y (zero without flow) at window grid point (8, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 821 -->
    <ScalarVariable name="window.v[9,21]" valueReference="30228" description="Superficial liquid velocity along y (zero without flow) at window grid point (9, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 822 -->
    <ScalarVariable name="window.v[10,21]" valueReference="30229" description="Superficial liquid velocity along y (zero without flow) at window grid point (10, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 823 -->
    <ScalarVariable name="window.v[11,21]" valueReference="30230" description="Superficial liquid velocity along y (zero without flow) at window grid point (11, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 824 -->
    <ScalarVariable name="window.liquid_fraction[1,1]" valueReference="40000" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 825 -->
    <ScalarVariable name="window.liquid_fraction[2,1]" valueReference="40001" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 826 -->
    <ScalarVariable name="window.liquid_fraction[3,1]" valueReference="40002" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 827 -->
    <ScalarVariable name="window.liquid_fraction[4,1]" valueReference="40003" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 828 -->
    <ScalarVariable name="window.liquid_fraction[5,1]" valueReference="40004" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 829 -->
    <ScalarVariable name="window.liquid_fraction[6,1]" valueReference="40005" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 830 -->
    <ScalarVariable name="window.liquid_fraction[7,1]" valueReference="40006" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 831 -->
    <ScalarVariable name="window.liquid_fraction[8,1]" valueReference="40007" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 832 -->
    <ScalarVariable name="window.liquid_fraction[9,1]" valueReference="40008" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 833 -->
    <ScalarVariable name="window.liquid_fraction[10,1]" valueReference="40009" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 834 -->
    <ScalarVariable name="window.liquid_fraction[11,1]" valueReference="40010" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 835 -->
    <ScalarVariable name="window.liquid_fraction[1,2]" valueReference="40011" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 836 -->
    <ScalarVariable name="window.liquid_fraction[2,2]" valueReference="40012" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 837 -->
    <ScalarVariable name="window.liquid_fraction[3,2]" valueReference="40013" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 838 -->
    <ScalarVariable name="window.liquid_fraction[4,2]" valueReference="40014" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 839 -->
    <ScalarVariable name="window.liquid_fraction[5,2]" valueReference="40015" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 840 -->
    <ScalarVariable name="window.liquid_fraction[6,2]" valueReference="40016" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 841 -->
    <ScalarVariable name="window.liquid_fraction[7,2]" valueReference="40017" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 842 -->
    <ScalarVariable name="window.liquid_fraction[8,2]" valueReference="40018" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 843 -->
    <ScalarVariable name="window.liquid_fraction[9,2]" valueReference="40019" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 844 -->
    <ScalarVariable name="window.liquid_fraction[10,2]" valueReference="40020" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 845 -->
    <ScalarVariable name="window.liquid_fraction[11,2]" valueReference="40021" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 846 -->
    <ScalarVariable name="window.liquid_fraction[1,3]" valueReference="40022" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 847 -->
    <ScalarVariable name="window.liquid_fraction[2,3]" valueReference="40023" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 848 -->
    <ScalarVariable name="window.liquid_fraction[3,3]" valueReference="40024" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 849 -->
    <ScalarVariable name="window.liquid_fraction[4,3]" valueReference="40025" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 850 -->
    <ScalarVariable name="window.liquid_fraction[5,3]" valueReference="40026" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 851 -->
    <ScalarVariable name="window.liquid_fraction[6,3]" valueReference="40027" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 852 -->
    <ScalarVariable name="window.liquid_fraction[7,3]" valueReference="40028" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 853 -->
    <ScalarVariable name="window.liquid_fraction[8,3]" valueReference="40029" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 854 -->
    <ScalarVariable name="window.liquid_fraction[9,3]" valueReference="40030" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 855 -->
    <ScalarVariable name="window.liquid_fraction[10,3]" valueReference="40031" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 856 -->
    <ScalarVariable name="window.liquid_fraction[11,3]" valueReference="40032" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 857 -->
    <ScalarVariable name="window.liquid_fraction[1,4]" valueReference="40033" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 858 -->
    <ScalarVariable name="window.liquid_fraction[2,4]" valueReference="40034" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 859 -->
    <ScalarVariable name="window.liquid_fraction[3,4]" valueReference="40035" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 860 -->
    <ScalarVariable name="window.liquid_fraction[4,4]" valueReference="40036" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 861 -->
    <ScalarVariable name="window.liquid_fraction[5,4]" valueReference="40037" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 862 -->
    <ScalarVariable name="window.liquid_fraction[6,4]" valueReference="40038" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 863 -->
    <ScalarVariable name="window.liquid_fraction[7,4]" valueReference="40039" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 864 -->
    <ScalarVariable name="window.liquid_fraction[8,4]" valueReference="40040" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 865 -->
    <ScalarVariable name="window.liquid_fraction[9,4]" valueReference="40041" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 866 -->
    <ScalarVariable name="window.liquid_fraction[10,4]" valueReference="40042" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 867 -->
    <ScalarVariable name="window.liquid_fraction[11,4]" valueReference="40043" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 868 -->
    <ScalarVariable name="window.liquid_fraction[1,5]" valueReference="40044" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 869 -->
    <ScalarVariable name="window.liquid_fraction[2,5]" valueReference="40045" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 870 -->
    <ScalarVariable name="window.liquid_fraction[3,5]" valueReference="40046" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 871 -->
    <ScalarVariable name="window.liquid_fraction[4,5]" valueReference="40047" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 872 -->
    <ScalarVariable name="window.liquid_fraction[5,5]" valueReference="40048" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 873 -->
    <ScalarVariable name="window.liquid_fraction[6,5]" valueReference="40049" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 874 -->
    <ScalarVariable name="window.liquid_fraction[7,5]" valueReference="40050" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 875 -->
    <ScalarVariable name="window.liquid_fraction[8,5]" valueReference="40051" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 876 -->
    <ScalarVariable name="window.liquid_fraction[9,5]" valueReference="40052" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 877 -->
    <ScalarVariable name="window.liquid_fraction[10,5]" valueReference="40053" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 878 -->
    <ScalarVariable name="window.liquid_fraction[11,5]" valueReference="40054" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 879 -->
    <ScalarVariable name="window.liquid_fraction[1,6]" valueReference="40055" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 880 -->
    <ScalarVariable name="window.liquid_fraction[2,6]" valueReference="40056" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 881 -->
    <ScalarVariable name="window.liquid_fraction[3,6]" valueReference="40057" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 882 -->
    <ScalarVariable name="window.liquid_fraction[4,6]" valueReference="40058" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 883 -->
    <ScalarVariable name="window.liquid_fraction[5,6]" valueReference="40059" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 884 -->
    <ScalarVariable name="window.liquid_fraction[6,6]" valueReference="40060" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 885 -->
    <ScalarVariable name="window.liquid_fraction[7,6]" valueReference="40061" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 886 -->
    <ScalarVariable name="window.liquid_fraction[8,6]" valueReference="40062" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 887 -->
    <ScalarVariable name="window.liquid_fraction[9,6]" valueReference="40063" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 888 -->
    <ScalarVariable name="window.liquid_fraction[10,6]" valueReference="40064" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 889 -->
    <ScalarVariable name="window.liquid_fraction[11,6]" valueReference="40065" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 890 -->
    <ScalarVariable name="window.liquid_fraction[1,7]" valueReference="40066" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 891 -->
    <ScalarVariable name="window.liquid_fraction[2,7]" valueReference="40067" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 892 -->
    <ScalarVariable name="window.liquid_fraction[3,7]" valueReference="40068" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 893 -->
    <ScalarVariable name="window.liquid_fraction[4,7]" valueReference="40069" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 894 -->
    <ScalarVariable name="window.liquid_fraction[5,7]" valueReference="40070" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 895 -->
    <ScalarVariable name="window.liquid_fraction[6,7]" valueReference="40071" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 896 -->
    <ScalarVariable name="window.liquid_fraction[7,7]" valueReference="40072" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 897 -->
    <ScalarVariable name="window.liquid_fraction[8,7]" valueReference="40073" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 898 -->
    <ScalarVariable name="window.liquid_fraction[9,7]" valueReference="40074" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 899 -->
    <ScalarVariable name="window.liquid_fraction[10,7]" valueReference="40075" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 900 -->
    <ScalarVariable name="window.liquid_fraction[11,7]" valueReference="40076" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 901 -->
    <ScalarVariable name="window.liquid_fraction[1,8]" valueReference="40077" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 902 -->
    <ScalarVariable name="window.liquid_fraction[2,8]" valueReference="40078" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 903 -->
    <ScalarVariable name="window.liquid_fraction[3,8]" valueReference="40079" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 904 -->
    <ScalarVariable name="window.liquid_fraction[4,8]" valueReference="40080" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 905 -->
    <ScalarVariable name="window.liquid_fraction[5,8]" valueReference="40081" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 906 -->
    <ScalarVariable name="window.liquid_fraction[6,8]" valueReference="40082" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 907 -->
    <ScalarVariable name="window.liquid_fraction[7,8]" valueReference="40083" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 908 -->
    <ScalarVariable name="window.liquid_fraction[8,8]" valueReference="40084" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 909 -->
    <ScalarVariable name="window.liquid_fraction[9,8]" valueReference="40085" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 910 -->
    <ScalarVariable name="window.liquid_fraction[10,8]" valueReference="40086" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 911 -->
    <ScalarVariable name="window.liquid_fraction[11,8]" valueReference="40087" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 912 -->
    <ScalarVariable name="window.liquid_fraction[1,9]" valueReference="40088" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 913 -->
    <ScalarVariable name="window.liquid_fraction[2,9]" valueReference="40089" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 914 -->
    <ScalarVariable name="window.liquid_fraction[3,9]" valueReference="40090" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 915 -->
    <ScalarVariable name="window.liquid_fraction[4,9]" valueReference="40091" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 916 -->
    <ScalarVariable name="window.liquid_fraction[5,9]" valueReference="40092" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 917 -->
    <ScalarVariable name="window.liquid_fraction[6,9]" valueReference="40093" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 918 -->
    <ScalarVariable name="window.liquid_fraction[7,9]" valueReference="40094" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 919 -->
    <ScalarVariable name="window.liquid_fraction[8,9]" valueReference="40095" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 920 -->
    <ScalarVariable name="window.liquid_fraction[9,9]" valueReference="40096" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 921 -->
    <ScalarVariable name="window.liquid_fraction[10,9]" valueReference="40097" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 922 -->
    <ScalarVariable name="window.liquid_fraction[11,9]" valueReference="40098" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 923 -->
    <ScalarVariable name="window.liquid_fraction[1,10]" valueReference="40099" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 924 -->
    <ScalarVariable name="window.liquid_fraction[2,10]" valueReference="40100" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 925 -->
    <ScalarVariable name="window.liquid_fraction[3,10]" valueReference="40101" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 926 -->
    <ScalarVariable name="window.liquid_fraction[4,10]" valueReference="40102" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 927 -->
    <ScalarVariable name="window.liquid_fraction[5,10]" valueReference="40103" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 928 -->
    <ScalarVariable name="window.liquid_fraction[6,10]" valueReference="40104" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 929 -->
    <ScalarVariable name="window.liquid_fraction[7,10]" valueReference="40105" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 930 -->
    <ScalarVariable name="window.liquid_fraction[8,10]" valueReference="40106" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 931 -->
    <ScalarVariable name="window.liquid_fraction[9,10]" valueReference="40107" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 932 -->
    <ScalarVariable name="window.liquid_fraction[10,10]" valueReference="40108" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 933 -->
    <ScalarVariable name="window.liquid_fraction[11,10]" valueReference="40109" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 934 -->
    <ScalarVariable name="window.liquid_fraction[1,11]" valueReference="40110" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 935 -->
    <ScalarVariable name="window.liquid_fraction[2,11]" valueReference="40111" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 936 -->
    <ScalarVariable name="window.liquid_fraction[3,11]" valueReference="40112" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 937 -->
    <ScalarVariable name="window.liquid_fraction[4,11]" valueReference="40113" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 938 -->
    <ScalarVariable name="window.liquid_fraction[5,11]" valueReference="40114" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 939 -->
    <ScalarVariable name="window.liquid_fraction[6,11]" valueReference="40115" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 940 -->
    <ScalarVariable name="window.liquid_fraction[7,11]" valueReference="40116" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 941 -->
    <ScalarVariable name="window.liquid_fraction[8,11]" valueReference="40117" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 942 -->
    <ScalarVariable name="window.liquid_fraction[9,11]" valueReference="40118" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 943 -->
    <ScalarVariable name="window.liquid_fraction[10,11]" valueReference="40119" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 944 -->
    <ScalarVariable name="window.liquid_fraction[11,11]" valueReference="40120" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 945 -->
    <ScalarVariable name="window.liquid_fraction[1,12]" valueReference="40121" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 946 -->
    <ScalarVariable name="window.liquid_fraction[2,12]" valueReference="40122" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 947 -->
    <ScalarVariable name="window.liquid_fraction[3,12]" valueReference="40123" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 948 -->
    <ScalarVariable name="window.liquid_fraction[4,12]" valueReference="40124" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 949 -->
    <ScalarVariable name="window.liquid_fraction[5,12]" valueReference="40125" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 950 -->
    <ScalarVariable name="window.liquid_fraction[6,12]" valueReference="40126" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 951 -->
    <ScalarVariable name="window.liquid_fraction[7,12]" valueReference="40127" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 952 -->
    <ScalarVariable name="window.liquid_fraction[8,12]" valueReference="40128" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 953 -->
    <ScalarVariable name="window.liquid_fraction[9,12]" valueReference="40129" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 954 -->
    <ScalarVariable name="window.liquid_fraction[10,12]" valueReference="40130" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 955 -->
    <ScalarVariable name="window.liquid_fraction[11,12]" valueReference="40131" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 956 -->
    <ScalarVariable name="window.liquid_fraction[1,13]" valueReference="40132" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 957 -->
    <ScalarVariable name="window.liquid_fraction[2,13]" valueReference="40133" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 958 -->
    <ScalarVariable name="window.liquid_fraction[3,13]" valueReference="40134" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 959 -->
    <ScalarVariable name="window.liquid_fraction[4,13]" valueReference="40135" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 960 -->
    <ScalarVariable name="window.liquid_fraction[5,13]" valueReference="40136" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 961 -->
    <ScalarVariable name="window.liquid_fraction[6,13]" valueReference="40137" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 962 -->
    <ScalarVariable name="window.liquid_fraction[7,13]" valueReference="40138" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 963 -->
    <ScalarVariable name="window.liquid_fraction[8,13]" valueReference="40139" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 964 -->
    <ScalarVariable name="window.liquid_fraction[9,13]" valueReference="40140" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 965 -->
    <ScalarVariable name="window.liquid_fraction[10,13]" valueReference="40141" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 966 -->
    <ScalarVariable name="window.liquid_fraction[11,13]" valueReference="40142" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 967 -->
    <ScalarVariable name="window.liquid_fraction[1,14]" valueReference="40143" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 968 -->
    <ScalarVariable name="window.liquid_fraction[2,14]" valueReference="40144" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 969 -->
    <ScalarVariable name="window.liquid_fraction[3,14]" valueReference="40145" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 970 -->
    <ScalarVariable name="window.liquid_fraction[4,14]" valueReference="40146" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 971 -->
    <ScalarVariable name="window.liquid_fraction[5,14]" valueReference="40147" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 972 -->
    <ScalarVariable name="window.liquid_fraction[6,14]" valueReference="40148" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 973 -->
    <ScalarVariable name="window.liquid_fraction[7,14]" valueReference="40149" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 974 -->
    <ScalarVariable name="window.liquid_fraction[8,14]" valueReference="40150" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 975 -->
    <ScalarVariable name="window.liquid_fraction[9,14]" valueReference="40151" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 976 -->
    <ScalarVariable name="window.liquid_fraction[10,14]" valueReference="40152" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 977 -->
    <ScalarVariable name="window.liquid_fraction[11,14]" valueReference="40153" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 978 -->
    <ScalarVariable name="window.liquid_fraction[1,15]" valueReference="40154" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 979 -->
    <ScalarVariable name="window.liquid_fraction[2,15]" valueReference="40155" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 980 -->
    <ScalarVariable name="window.liquid_fraction[3,15]" valueReference="40156" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 981 -->
    <ScalarVariable name="window.liquid_fraction[4,15]" valueReference="40157" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 982 -->
    <ScalarVariable name="window.liquid_fraction[5,15]" valueReference="40158" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 983 -->
    <ScalarVariable name="window.liquid_fraction[6,15]" valueReference="40159" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 984 -->
    <ScalarVariable name="window.liquid_fraction[7,15]" valueReference="40160" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 985 -->
    <ScalarVariable name="window.liquid_fraction[8,15]" valueReference="40161" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 986 -->
    <ScalarVariable name="window.liquid_fraction[9,15]" valueReference="40162" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 987 -->
    <ScalarVariable name="window.liquid_fraction[10,15]" valueReference="40163" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 988 -->
    <ScalarVariable name="window.liquid_fraction[11,15]" valueReference="40164" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 989 -->
    <ScalarVariable name="window.liquid_fraction[1,16]" valueReference="40165" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 990 -->
    <ScalarVariable name="window.liquid_fraction[2,16]" valueReference="40166" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 991 -->
    <ScalarVariable name="window.liquid_fraction[3,16]" valueReference="40167" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 992 -->
    <ScalarVariable name="window.liquid_fraction[4,16]" valueReference="40168" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 993 -->
    <ScalarVariable name="window.liquid_fraction[5,16]" valueReference="40169" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 994 -->
    <ScalarVariable name="window.liquid_fraction[6,16]" valueReference="40170" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 995 -->
    <ScalarVariable name="window.liquid_fraction[7,16]" valueReference="40171" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 996 -->
    <ScalarVariable name="window.liquid_fraction[8,16]" valueReference="40172" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 997 -->
    <ScalarVariable name="window.liquid_fraction[9,16]" valueReference="40173" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 998 -->
    <ScalarVariable name="window.liquid_fraction[10,16]" valueReference="40174" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 999 -->
    <ScalarVariable name="window.liquid_fraction[11,16]" valueReference="40175" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1000 -->
    <ScalarVariable name="window.liquid_fraction[1,17]" valueReference="40176" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1001 -->
    <ScalarVariable name="window.liquid_fraction[2,17]" valueReference="40177" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1002 -->
    <ScalarVariable name="window.liquid_fraction[3,17]" valueReference="40178" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1003 -->
    <ScalarVariable name="window.liquid_fraction[4,17]" valueReference="40179" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1004 -->
    <ScalarVariable name="window.liquid_fraction[5,17]" valueReference="40180" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1005 -->
    <ScalarVariable name="window.liquid_fraction[6,17]" valueReference="40181" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1006 -->
    <ScalarVariable name="window.liquid_fraction[7,17]" valueReference="40182" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1007 -->
    <ScalarVariable name="window.liquid_fraction[8,17]" valueReference="40183" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1008 -->
    <ScalarVariable name="window.liquid_fraction[9,17]" valueReference="40184" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1009 -->
    <ScalarVariable name="window.liquid_fraction[10,17]" valueReference="40185" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1010 -->
    <ScalarVariable name="window.liquid_fraction[11,17]" valueReference="40186" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1011 -->
    <ScalarVariable name="window.liquid_fraction[1,18]" valueReference="40187" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1012 -->
    <ScalarVariable name="window.liquid_fraction[2,18]" valueReference="40188" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1013 -->
    <ScalarVariable name="window.liquid_fraction[3,18]" valueReference="40189" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1014 -->
    <ScalarVariable name="window.liquid_fraction[4,18]" valueReference="40190" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1015 -->
    <ScalarVariable name="window.liquid_fraction[5,18]" valueReference="40191" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1016 -->
    <ScalarVariable name="window.liquid_fraction[6,18]" valueReference="40192" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1017 -->
    <ScalarVariable name="window.liquid_fraction[7,18]" valueReference="40193" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1018 -->
    <ScalarVariable name="window.liquid_fraction[8,18]" valueReference="40194" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1019 -->
    <ScalarVariable name="window.liquid_fraction[9,18]" valueReference="40195" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1020 -->
    <ScalarVariable name="window.liquid_fraction[10,18]" valueReference="40196" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1021 -->
    <ScalarVariable name="window.liquid_fraction[11,18]" valueReference="40197" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1022 -->
    <ScalarVariable name="window.liquid_fraction[1,19]" valueReference="40198" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1023 -->
    <ScalarVariable name="window.liquid_fraction[2,19]" valueReference="40199" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1024 -->
    <ScalarVariable name="window.liquid_fraction[3,19]" valueReference="40200" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1025 -->
    <ScalarVariable name="window.liquid_fraction[4,19]" valueReference="40201" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1026 -->
    <ScalarVariable name="window.liquid_fraction[5,19]" valueReference="40202" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1027 -->
    <ScalarVariable name="window.liquid_fraction[6,19]" valueReference="40203" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1028 -->
    <ScalarVariable name="window.liquid_fraction[7,19]" valueReference="40204" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1029 -->
    <ScalarVariable name="window.liquid_fraction[8,19]" valueReference="40205" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1030 -->
    <ScalarVariable name="window.liquid_fraction[9,19]" valueReference="40206" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1031 -->
    <ScalarVariable name="window.liquid_fraction[10,19]" valueReference="40207" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1032 -->
    <ScalarVariable name="window.liquid_fraction[11,19]" valueReference="40208" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1033 -->
    <ScalarVariable name="window.liquid_fraction[1,20]" valueReference="40209" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1034 -->
    <ScalarVariable name="window.liquid_fraction[2,20]" valueReference="40210" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1035 -->
    <ScalarVariable name="window.liquid_fraction[3,20]" valueReference="40211" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1036 -->
    <ScalarVariable name="window.liquid_fraction[4,20]" valueReference="40212" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1037 -->
    <ScalarVariable name="window.liquid_fraction[5,20]" valueReference="40213" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1038 -->
    <ScalarVariable name="window.liquid_fraction[6,20]" valueReference="40214" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1039 -->
    <ScalarVariable name="window.liquid_fraction[7,20]" valueReference="40215" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1040 -->
    <ScalarVariable name="window.liquid_fraction[8,20]" valueReference="40216" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1041 -->
    <ScalarVariable name="window.liquid_fraction[9,20]" valueReference="40217" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1042 -->
    <ScalarVariable name="window.liquid_fraction[10,20]" valueReference="40218" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1043 -->
    <ScalarVariable name="window.liquid_fraction[11,20]" valueReference="40219" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1044 -->
    <ScalarVariable name="window.liquid_fraction[1,21]" valueReference="40220" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (1, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1045 -->
    <ScalarVariable name="window.liquid_fraction[2,21]" valueReference="40221" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (2, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1046 -->
    <ScalarVariable name="window.liquid_fraction[3,21]" valueReference="40222" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (3, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1047 -->
    <ScalarVariable name="window.liquid_fraction[4,21]" valueReference="40223" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (4, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1048 -->
    <ScalarVariable name="window.liquid_fraction[5,21]" valueReference="40224" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (5, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1049 -->
    <ScalarVariable name="window.liquid_fraction[6,21]" valueReference="40225" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (6, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1050 -->
    <ScalarVariable name="window.liquid_fraction[7,21]" valueReference="40226" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (7, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1051 -->
    <ScalarVariable name="window.liquid_fraction[8,21]" valueReference="40227" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (8, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1052 -->
    <ScalarVariable name="window.liquid_fraction[9,21]" valueReference="40228" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (9, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1053 -->
    <ScalarVariable name="window.liquid_fraction[10,21]" valueReference="40229" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (10, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1054 -->
    <ScalarVariable name="window.liquid_fraction[11,21]" valueReference="40230" description="Liquid volume fraction g_l (interstitial velocity = window.u / g_l) at window grid point (11, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1055 -->
    <ScalarVariable name="window.porosity[1,1]" valueReference="50000" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1056 -->
    <ScalarVariable name="window.porosity[2,1]" valueReference="50001" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1057 -->
    <ScalarVariable name="window.porosity[3,1]" valueReference="50002" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1058 -->
    <ScalarVariable name="window.porosity[4,1]" valueReference="50003" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1059 -->
    <ScalarVariable name="window.porosity[5,1]" valueReference="50004" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1060 -->
    <ScalarVariable name="window.porosity[6,1]" valueReference="50005" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1061 -->
    <ScalarVariable name="window.porosity[7,1]" valueReference="50006" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1062 -->
    <ScalarVariable name="window.porosity[8,1]" valueReference="50007" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1063 -->
    <ScalarVariable name="window.porosity[9,1]" valueReference="50008" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1064 -->
    <ScalarVariable name="window.porosity[10,1]" valueReference="50009" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1065 -->
    <ScalarVariable name="window.porosity[11,1]" valueReference="50010" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 1) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1066 -->
    <ScalarVariable name="window.porosity[1,2]" valueReference="50011" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1067 -->
    <ScalarVariable name="window.porosity[2,2]" valueReference="50012" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1068 -->
    <ScalarVariable name="window.porosity[3,2]" valueReference="50013" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1069 -->
    <ScalarVariable name="window.porosity[4,2]" valueReference="50014" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1070 -->
    <ScalarVariable name="window.porosity[5,2]" valueReference="50015" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1071 -->
    <ScalarVariable name="window.porosity[6,2]" valueReference="50016" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1072 -->
    <ScalarVariable name="window.porosity[7,2]" valueReference="50017" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1073 -->
    <ScalarVariable name="window.porosity[8,2]" valueReference="50018" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1074 -->
    <ScalarVariable name="window.porosity[9,2]" valueReference="50019" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1075 -->
    <ScalarVariable name="window.porosity[10,2]" valueReference="50020" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1076 -->
    <ScalarVariable name="window.porosity[11,2]" valueReference="50021" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 2) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1077 -->
    <ScalarVariable name="window.porosity[1,3]" valueReference="50022" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1078 -->
    <ScalarVariable name="window.porosity[2,3]" valueReference="50023" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1079 -->
    <ScalarVariable name="window.porosity[3,3]" valueReference="50024" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1080 -->
    <ScalarVariable name="window.porosity[4,3]" valueReference="50025" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1081 -->
    <ScalarVariable name="window.porosity[5,3]" valueReference="50026" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1082 -->
    <ScalarVariable name="window.porosity[6,3]" valueReference="50027" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1083 -->
    <ScalarVariable name="window.porosity[7,3]" valueReference="50028" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1084 -->
    <ScalarVariable name="window.porosity[8,3]" valueReference="50029" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1085 -->
    <ScalarVariable name="window.porosity[9,3]" valueReference="50030" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1086 -->
    <ScalarVariable name="window.porosity[10,3]" valueReference="50031" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1087 -->
    <ScalarVariable name="window.porosity[11,3]" valueReference="50032" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 3) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1088 -->
    <ScalarVariable name="window.porosity[1,4]" valueReference="50033" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1089 -->
    <ScalarVariable name="window.porosity[2,4]" valueReference="50034" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1090 -->
    <ScalarVariable name="window.porosity[3,4]" valueReference="50035" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1091 -->
    <ScalarVariable name="window.porosity[4,4]" valueReference="50036" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1092 -->
    <ScalarVariable name="window.porosity[5,4]" valueReference="50037" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1093 -->
    <ScalarVariable name="window.porosity[6,4]" valueReference="50038" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1094 -->
    <ScalarVariable name="window.porosity[7,4]" valueReference="50039" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1095 -->
    <ScalarVariable name="window.porosity[8,4]" valueReference="50040" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1096 -->
    <ScalarVariable name="window.porosity[9,4]" valueReference="50041" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1097 -->
    <ScalarVariable name="window.porosity[10,4]" valueReference="50042" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1098 -->
    <ScalarVariable name="window.porosity[11,4]" valueReference="50043" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 4) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1099 -->
    <ScalarVariable name="window.porosity[1,5]" valueReference="50044" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1100 -->
    <ScalarVariable name="window.porosity[2,5]" valueReference="50045" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1101 -->
    <ScalarVariable name="window.porosity[3,5]" valueReference="50046" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1102 -->
    <ScalarVariable name="window.porosity[4,5]" valueReference="50047" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1103 -->
    <ScalarVariable name="window.porosity[5,5]" valueReference="50048" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1104 -->
    <ScalarVariable name="window.porosity[6,5]" valueReference="50049" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1105 -->
    <ScalarVariable name="window.porosity[7,5]" valueReference="50050" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1106 -->
    <ScalarVariable name="window.porosity[8,5]" valueReference="50051" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1107 -->
    <ScalarVariable name="window.porosity[9,5]" valueReference="50052" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1108 -->
    <ScalarVariable name="window.porosity[10,5]" valueReference="50053" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1109 -->
    <ScalarVariable name="window.porosity[11,5]" valueReference="50054" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 5) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1110 -->
    <ScalarVariable name="window.porosity[1,6]" valueReference="50055" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1111 -->
    <ScalarVariable name="window.porosity[2,6]" valueReference="50056" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1112 -->
    <ScalarVariable name="window.porosity[3,6]" valueReference="50057" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1113 -->
    <ScalarVariable name="window.porosity[4,6]" valueReference="50058" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1114 -->
    <ScalarVariable name="window.porosity[5,6]" valueReference="50059" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1115 -->
    <ScalarVariable name="window.porosity[6,6]" valueReference="50060" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1116 -->
    <ScalarVariable name="window.porosity[7,6]" valueReference="50061" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1117 -->
    <ScalarVariable name="window.porosity[8,6]" valueReference="50062" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1118 -->
    <ScalarVariable name="window.porosity[9,6]" valueReference="50063" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1119 -->
    <ScalarVariable name="window.porosity[10,6]" valueReference="50064" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1120 -->
    <ScalarVariable name="window.porosity[11,6]" valueReference="50065" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 6) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1121 -->
    <ScalarVariable name="window.porosity[1,7]" valueReference="50066" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1122 -->
    <ScalarVariable name="window.porosity[2,7]" valueReference="50067" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1123 -->
    <ScalarVariable name="window.porosity[3,7]" valueReference="50068" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1124 -->
    <ScalarVariable name="window.porosity[4,7]" valueReference="50069" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1125 -->
    <ScalarVariable name="window.porosity[5,7]" valueReference="50070" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1126 -->
    <ScalarVariable name="window.porosity[6,7]" valueReference="50071" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1127 -->
    <ScalarVariable name="window.porosity[7,7]" valueReference="50072" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1128 -->
    <ScalarVariable name="window.porosity[8,7]" valueReference="50073" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1129 -->
    <ScalarVariable name="window.porosity[9,7]" valueReference="50074" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1130 -->
    <ScalarVariable name="window.porosity[10,7]" valueReference="50075" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1131 -->
    <ScalarVariable name="window.porosity[11,7]" valueReference="50076" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 7) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1132 -->
    <ScalarVariable name="window.porosity[1,8]" valueReference="50077" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1133 -->
    <ScalarVariable name="window.porosity[2,8]" valueReference="50078" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1134 -->
    <ScalarVariable name="window.porosity[3,8]" valueReference="50079" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1135 -->
    <ScalarVariable name="window.porosity[4,8]" valueReference="50080" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1136 -->
    <ScalarVariable name="window.porosity[5,8]" valueReference="50081" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1137 -->
    <ScalarVariable name="window.porosity[6,8]" valueReference="50082" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1138 -->
    <ScalarVariable name="window.porosity[7,8]" valueReference="50083" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1139 -->
    <ScalarVariable name="window.porosity[8,8]" valueReference="50084" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1140 -->
    <ScalarVariable name="window.porosity[9,8]" valueReference="50085" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1141 -->
    <ScalarVariable name="window.porosity[10,8]" valueReference="50086" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1142 -->
    <ScalarVariable name="window.porosity[11,8]" valueReference="50087" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 8) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1143 -->
    <ScalarVariable name="window.porosity[1,9]" valueReference="50088" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1144 -->
    <ScalarVariable name="window.porosity[2,9]" valueReference="50089" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1145 -->
    <ScalarVariable name="window.porosity[3,9]" valueReference="50090" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1146 -->
    <ScalarVariable name="window.porosity[4,9]" valueReference="50091" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1147 -->
    <ScalarVariable name="window.porosity[5,9]" valueReference="50092" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1148 -->
    <ScalarVariable name="window.porosity[6,9]" valueReference="50093" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1149 -->
    <ScalarVariable name="window.porosity[7,9]" valueReference="50094" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1150 -->
    <ScalarVariable name="window.porosity[8,9]" valueReference="50095" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1151 -->
    <ScalarVariable name="window.porosity[9,9]" valueReference="50096" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1152 -->
    <ScalarVariable name="window.porosity[10,9]" valueReference="50097" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1153 -->
    <ScalarVariable name="window.porosity[11,9]" valueReference="50098" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 9) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1154 -->
    <ScalarVariable name="window.porosity[1,10]" valueReference="50099" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1155 -->
    <ScalarVariable name="window.porosity[2,10]" valueReference="50100" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1156 -->
    <ScalarVariable name="window.porosity[3,10]" valueReference="50101" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1157 -->
    <ScalarVariable name="window.porosity[4,10]" valueReference="50102" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1158 -->
    <ScalarVariable name="window.porosity[5,10]" valueReference="50103" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1159 -->
    <ScalarVariable name="window.porosity[6,10]" valueReference="50104" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1160 -->
    <ScalarVariable name="window.porosity[7,10]" valueReference="50105" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1161 -->
    <ScalarVariable name="window.porosity[8,10]" valueReference="50106" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1162 -->
    <ScalarVariable name="window.porosity[9,10]" valueReference="50107" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1163 -->
    <ScalarVariable name="window.porosity[10,10]" valueReference="50108" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1164 -->
    <ScalarVariable name="window.porosity[11,10]" valueReference="50109" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 10) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1165 -->
    <ScalarVariable name="window.porosity[1,11]" valueReference="50110" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1166 -->
    <ScalarVariable name="window.porosity[2,11]" valueReference="50111" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1167 -->
    <ScalarVariable name="window.porosity[3,11]" valueReference="50112" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1168 -->
    <ScalarVariable name="window.porosity[4,11]" valueReference="50113" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1169 -->
    <ScalarVariable name="window.porosity[5,11]" valueReference="50114" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1170 -->
    <ScalarVariable name="window.porosity[6,11]" valueReference="50115" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1171 -->
    <ScalarVariable name="window.porosity[7,11]" valueReference="50116" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1172 -->
    <ScalarVariable name="window.porosity[8,11]" valueReference="50117" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1173 -->
    <ScalarVariable name="window.porosity[9,11]" valueReference="50118" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1174 -->
    <ScalarVariable name="window.porosity[10,11]" valueReference="50119" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1175 -->
    <ScalarVariable name="window.porosity[11,11]" valueReference="50120" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 11) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1176 -->
    <ScalarVariable name="window.porosity[1,12]" valueReference="50121" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1177 -->
    <ScalarVariable name="window.porosity[2,12]" valueReference="50122" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1178 -->
    <ScalarVariable name="window.porosity[3,12]" valueReference="50123" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1179 -->
    <ScalarVariable name="window.porosity[4,12]" valueReference="50124" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1180 -->
    <ScalarVariable name="window.porosity[5,12]" valueReference="50125" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1181 -->
    <ScalarVariable name="window.porosity[6,12]" valueReference="50126" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1182 -->
    <ScalarVariable name="window.porosity[7,12]" valueReference="50127" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1183 -->
    <ScalarVariable name="window.porosity[8,12]" valueReference="50128" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1184 -->
    <ScalarVariable name="window.porosity[9,12]" valueReference="50129" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1185 -->
    <ScalarVariable name="window.porosity[10,12]" valueReference="50130" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1186 -->
    <ScalarVariable name="window.porosity[11,12]" valueReference="50131" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 12) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1187 -->
    <ScalarVariable name="window.porosity[1,13]" valueReference="50132" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1188 -->
    <ScalarVariable name="window.porosity[2,13]" valueReference="50133" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1189 -->
    <ScalarVariable name="window.porosity[3,13]" valueReference="50134" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1190 -->
    <ScalarVariable name="window.porosity[4,13]" valueReference="50135" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1191 -->
    <ScalarVariable name="window.porosity[5,13]" valueReference="50136" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1192 -->
    <ScalarVariable name="window.porosity[6,13]" valueReference="50137" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1193 -->
    <ScalarVariable name="window.porosity[7,13]" valueReference="50138" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1194 -->
    <ScalarVariable name="window.porosity[8,13]" valueReference="50139" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1195 -->
    <ScalarVariable name="window.porosity[9,13]" valueReference="50140" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1196 -->
    <ScalarVariable name="window.porosity[10,13]" valueReference="50141" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1197 -->
    <ScalarVariable name="window.porosity[11,13]" valueReference="50142" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 13) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1198 -->
    <ScalarVariable name="window.porosity[1,14]" valueReference="50143" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1199 -->
    <ScalarVariable name="window.porosity[2,14]" valueReference="50144" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1200 -->
    <ScalarVariable name="window.porosity[3,14]" valueReference="50145" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1201 -->
    <ScalarVariable name="window.porosity[4,14]" valueReference="50146" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1202 -->
    <ScalarVariable name="window.porosity[5,14]" valueReference="50147" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1203 -->
    <ScalarVariable name="window.porosity[6,14]" valueReference="50148" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1204 -->
    <ScalarVariable name="window.porosity[7,14]" valueReference="50149" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1205 -->
    <ScalarVariable name="window.porosity[8,14]" valueReference="50150" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1206 -->
    <ScalarVariable name="window.porosity[9,14]" valueReference="50151" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1207 -->
    <ScalarVariable name="window.porosity[10,14]" valueReference="50152" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1208 -->
    <ScalarVariable name="window.porosity[11,14]" valueReference="50153" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 14) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1209 -->
    <ScalarVariable name="window.porosity[1,15]" valueReference="50154" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1210 -->
    <ScalarVariable name="window.porosity[2,15]" valueReference="50155" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1211 -->
    <ScalarVariable name="window.porosity[3,15]" valueReference="50156" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1212 -->
    <ScalarVariable name="window.porosity[4,15]" valueReference="50157" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1213 -->
    <ScalarVariable name="window.porosity[5,15]" valueReference="50158" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1214 -->
    <ScalarVariable name="window.porosity[6,15]" valueReference="50159" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1215 -->
    <ScalarVariable name="window.porosity[7,15]" valueReference="50160" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1216 -->
    <ScalarVariable name="window.porosity[8,15]" valueReference="50161" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1217 -->
    <ScalarVariable name="window.porosity[9,15]" valueReference="50162" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1218 -->
    <ScalarVariable name="window.porosity[10,15]" valueReference="50163" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1219 -->
    <ScalarVariable name="window.porosity[11,15]" valueReference="50164" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 15) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1220 -->
    <ScalarVariable name="window.porosity[1,16]" valueReference="50165" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1221 -->
    <ScalarVariable name="window.porosity[2,16]" valueReference="50166" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1222 -->
    <ScalarVariable name="window.porosity[3,16]" valueReference="50167" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1223 -->
    <ScalarVariable name="window.porosity[4,16]" valueReference="50168" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1224 -->
    <ScalarVariable name="window.porosity[5,16]" valueReference="50169" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1225 -->
    <ScalarVariable name="window.porosity[6,16]" valueReference="50170" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1226 -->
    <ScalarVariable name="window.porosity[7,16]" valueReference="50171" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1227 -->
    <ScalarVariable name="window.porosity[8,16]" valueReference="50172" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1228 -->
    <ScalarVariable name="window.porosity[9,16]" valueReference="50173" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1229 -->
    <ScalarVariable name="window.porosity[10,16]" valueReference="50174" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1230 -->
    <ScalarVariable name="window.porosity[11,16]" valueReference="50175" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 16) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1231 -->
    <ScalarVariable name="window.porosity[1,17]" valueReference="50176" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1232 -->
    <ScalarVariable name="window.porosity[2,17]" valueReference="50177" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1233 -->
    <ScalarVariable name="window.porosity[3,17]" valueReference="50178" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1234 -->
    <ScalarVariable name="window.porosity[4,17]" valueReference="50179" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1235 -->
    <ScalarVariable name="window.porosity[5,17]" valueReference="50180" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1236 -->
    <ScalarVariable name="window.porosity[6,17]" valueReference="50181" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1237 -->
    <ScalarVariable name="window.porosity[7,17]" valueReference="50182" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1238 -->
    <ScalarVariable name="window.porosity[8,17]" valueReference="50183" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1239 -->
    <ScalarVariable name="window.porosity[9,17]" valueReference="50184" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1240 -->
    <ScalarVariable name="window.porosity[10,17]" valueReference="50185" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1241 -->
    <ScalarVariable name="window.porosity[11,17]" valueReference="50186" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 17) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1242 -->
    <ScalarVariable name="window.porosity[1,18]" valueReference="50187" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1243 -->
    <ScalarVariable name="window.porosity[2,18]" valueReference="50188" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1244 -->
    <ScalarVariable name="window.porosity[3,18]" valueReference="50189" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1245 -->
    <ScalarVariable name="window.porosity[4,18]" valueReference="50190" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1246 -->
    <ScalarVariable name="window.porosity[5,18]" valueReference="50191" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1247 -->
    <ScalarVariable name="window.porosity[6,18]" valueReference="50192" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1248 -->
    <ScalarVariable name="window.porosity[7,18]" valueReference="50193" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1249 -->
    <ScalarVariable name="window.porosity[8,18]" valueReference="50194" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1250 -->
    <ScalarVariable name="window.porosity[9,18]" valueReference="50195" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1251 -->
    <ScalarVariable name="window.porosity[10,18]" valueReference="50196" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1252 -->
    <ScalarVariable name="window.porosity[11,18]" valueReference="50197" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 18) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1253 -->
    <ScalarVariable name="window.porosity[1,19]" valueReference="50198" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1254 -->
    <ScalarVariable name="window.porosity[2,19]" valueReference="50199" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1255 -->
    <ScalarVariable name="window.porosity[3,19]" valueReference="50200" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1256 -->
    <ScalarVariable name="window.porosity[4,19]" valueReference="50201" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1257 -->
    <ScalarVariable name="window.porosity[5,19]" valueReference="50202" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1258 -->
    <ScalarVariable name="window.porosity[6,19]" valueReference="50203" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1259 -->
    <ScalarVariable name="window.porosity[7,19]" valueReference="50204" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1260 -->
    <ScalarVariable name="window.porosity[8,19]" valueReference="50205" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1261 -->
    <ScalarVariable name="window.porosity[9,19]" valueReference="50206" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1262 -->
    <ScalarVariable name="window.porosity[10,19]" valueReference="50207" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1263 -->
    <ScalarVariable name="window.porosity[11,19]" valueReference="50208" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 19) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1264 -->
    <ScalarVariable name="window.porosity[1,20]" valueReference="50209" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1265 -->
    <ScalarVariable name="window.porosity[2,20]" valueReference="50210" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1266 -->
    <ScalarVariable name="window.porosity[3,20]" valueReference="50211" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1267 -->
    <ScalarVariable name="window.porosity[4,20]" valueReference="50212" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1268 -->
    <ScalarVariable name="window.porosity[5,20]" valueReference="50213" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1269 -->
    <ScalarVariable name="window.porosity[6,20]" valueReference="50214" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1270 -->
    <ScalarVariable name="window.porosity[7,20]" valueReference="50215" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1271 -->
    <ScalarVariable name="window.porosity[8,20]" valueReference="50216" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1272 -->
    <ScalarVariable name="window.porosity[9,20]" valueReference="50217" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1273 -->
    <ScalarVariable name="window.porosity[10,20]" valueReference="50218" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1274 -->
    <ScalarVariable name="window.porosity[11,20]" valueReference="50219" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 20) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1275 -->
    <ScalarVariable name="window.porosity[1,21]" valueReference="50220" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (1, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1276 -->
    <ScalarVariable name="window.porosity[2,21]" valueReference="50221" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (2, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1277 -->
    <ScalarVariable name="window.porosity[3,21]" valueReference="50222" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (3, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1278 -->
    <ScalarVariable name="window.porosity[4,21]" valueReference="50223" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (4, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1279 -->
    <ScalarVariable name="window.porosity[5,21]" valueReference="50224" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (5, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1280 -->
    <ScalarVariable name="window.porosity[6,21]" valueReference="50225" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (6, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1281 -->
    <ScalarVariable name="window.porosity[7,21]" valueReference="50226" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (7, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1282 -->
    <ScalarVariable name="window.porosity[8,21]" valueReference="50227" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (8, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1283 -->
    <ScalarVariable name="window.porosity[9,21]" valueReference="50228" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (9, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1284 -->
    <ScalarVariable name="window.porosity[10,21]" valueReference="50229" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (10, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1285 -->
    <ScalarVariable name="window.porosity[11,21]" valueReference="50230" description="Hydrogen pore volume fraction N V_P (zero when physics.porosity is off) at window grid point (11, 21) of 11 × 21 spanning window.x0 .. x0 + width, window.y0 .. y0 + height" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 1286 -->
    <ScalarVariable name="origin.x" valueReference="100" description="x of the point where external pore origins are added (casting coordinates); read when origin.density has increased, then it must lie in [window.x0, window.x0 + window.width]" causality="input" variability="continuous">
      <Real unit="m" start="0.013000000000000001"/>
    </ScalarVariable>
    <!-- 1287 -->
    <ScalarVariable name="origin.y" valueReference="101" description="y of the point where external pore origins are added; read when origin.density has increased, then it must lie in [window.y0, window.y0 + window.height]" causality="input" variability="continuous">
      <Real unit="m" start="0.06"/>
    </ScalarVariable>
    <!-- 1288 -->
    <ScalarVariable name="origin.density" valueReference="102" description="Cumulative pore-origin density requested by an external model (the bifilm feedback): each fmi2DoStep adds the increase since the previous fmi2DoStep to the cell at (origin.x, origin.y) before advancing; these origins become pores where p + 2 sigma/r0 &lt; p_S (PHYSICS.md (2.5b)). Never decreases: a value below the one already applied, or an increase with physics.porosity off, is an fmi2Error" causality="input" variability="continuous">
      <Real unit="1/m3" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
      <Unknown index="1258"/>
      <Unknown index="1259"/>
      <Unknown index="1260"/>
      <Unknown index="1261"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1264"/>
      <Unknown index="1265"/>
      <Unknown index="1266"/>
      <Unknown index="1267"/>
      <Unknown index="1268"/>
      <Unknown index="1269"/>
      <Unknown index="1270"/>
      <Unknown index="1271"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1274"/>
      <Unknown index="1275"/>
      <Unknown index="1276"/>
      <Unknown index="1277"/>
      <Unknown index="1278"/>
      <Unknown index="1279"/>
      <Unknown index="1280"/>
      <Unknown index="1281"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1284"/>
      <Unknown index="1285"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
      <Unknown index="1258"/>
      <Unknown index="1259"/>
      <Unknown index="1260"/>
      <Unknown index="1261"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1264"/>
      <Unknown index="1265"/>
      <Unknown index="1266"/>
      <Unknown index="1267"/>
      <Unknown index="1268"/>
      <Unknown index="1269"/>
      <Unknown index="1270"/>
      <Unknown index="1271"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1274"/>
      <Unknown index="1275"/>
      <Unknown index="1276"/>
      <Unknown index="1277"/>
      <Unknown index="1278"/>
      <Unknown index="1279"/>
      <Unknown index="1280"/>
      <Unknown index="1281"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1284"/>
      <Unknown index="1285"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
