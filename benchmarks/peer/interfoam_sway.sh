#!/usr/bin/env bash
# The peer run of the forced-sway benchmark (docs/references.md §1): OpenFOAM's interFoam on
# the 2-D tank l = 1 m x 0.6 m, h = 0.3 m, swayed as a = 5 mm sin(0.95 omega_1 t) for 10 s with a
# co-moving start (the mesh moves as a solid body and the liquid starts with the tank's velocity).
# Writes, in OUT_DIR, the case, its log, cpu_seconds and elevation.csv: t, the elevation averaged
# over x in [0, 0.02] m from the left wall and the same at the right wall (the mean over that band
# is the elevation at 0.01 m to O(k^2 w^2 / 24), 2e-4 of it), with grid, steps, max_co and
# air_density. `bench_slosh_core --peer --interfoam OUT_DIR` measures the series against the
# converged solution; `--interfoam-air DIR_A DIR_B` extrapolates two runs that differ only in the
# air density to none (the problem shipslosh and linear theory solve).
#
# Usage: benchmarks/peer/interfoam_sway.sh NX NZ OUT_DIR [maxCo] [air density, kg/m^3] [maxDeltaT, s]
# Needs OpenFOAM v1912 (Debian 12: apt-get install openfoam); not part of the build or of CI.
set -euo pipefail
nx=${1:?NX}; nz=${2:?NZ}; out=${3:?OUT_DIR}; max_co=${4:-0.5}; air_density=${5:-1}; max_delta_t=${6:-0.01}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export WM_PROJECT_DIR=/usr/share/openfoam
set +u
# shellcheck disable=SC1091
source /usr/share/openfoam/etc/bashrc >/dev/null 2>&1 || true
set -u
command -v interFoam >/dev/null || { echo "interFoam not found (apt-get install openfoam)" >&2; exit 1; }

l=1.0; height=0.6; depth=0.3; thickness=0.1; amplitude=0.005
# sigma = 0.95 omega_1, omega_1^2 = g (pi/l) tanh(pi h / l)
sigma=$(awk -v l=$l -v h=$depth 'BEGIN { k = 3.141592653589793 / l; print 0.95 * sqrt(9.81 * k * (exp(2*k*h) - 1) / (exp(2*k*h) + 1)) }')
u0=$(awk -v a=$amplitude -v s="$sigma" 'BEGIN { printf "%.10g", a * s }')

rm -rf "$out"
mkdir -p "$out"/{0,constant,system}
cd "$out"
header() {  # class object
  printf 'FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    object %s;\n}\n' "$1" "$2"
}
{ header dictionary blockMeshDict; cat <<DICT
convertToMeters 1;
vertices ((0 0 0) ($l 0 0) ($l $height 0) (0 $height 0)
          (0 0 $thickness) ($l 0 $thickness) ($l $height $thickness) (0 $height $thickness));
blocks (hex (0 1 2 3 4 5 6 7) ($nx $nz 1) simpleGrading (1 1 1));
boundary
(
    walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
DICT
} > system/blockMeshDict

{ header dictionary controlDict; cat <<DICT
application interFoam;
startFrom startTime;
startTime 0;
stopAt endTime;
endTime 10;
deltaT 0.001;
writeControl adjustableRunTime;
writeInterval 10;
purgeWrite 0;
writeFormat ascii;
writePrecision 8;
timeFormat general;
timePrecision 6;
runTimeModifiable no;
adjustTimeStep yes;
maxCo $max_co;
maxAlphaCo $max_co;
maxDeltaT $max_delta_t;
functions
{
    left
    {
        type volFieldValue;
        libs ("libfieldFunctionObjects.so");
        writeControl timeStep;
        writeInterval 1;
        log false;
        writeFields false;
        regionType cellZone;
        name leftBand;
        operation volIntegrate;
        fields (alpha.water);
    }
    right
    {
        \$left;
        name rightBand;
    }
}
DICT
} > system/controlDict

{ header dictionary fvSchemes; cat <<'DICT'
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    div(rhoPhi,U) Gauss linearUpwind grad(U);
    div(phi,alpha) Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
DICT
} > system/fvSchemes

{ header dictionary fvSolution; cat <<'DICT'
solvers
{
    "alpha.water.*"
    {
        nAlphaCorr 2; nAlphaSubCycles 1; cAlpha 1;
        MULESCorr yes; nLimiterIter 3;
        solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0;
    }
    "pcorr.*" { solver PCG; preconditioner DIC; tolerance 1e-5; relTol 0; }
    p_rgh { solver PCG; preconditioner DIC; tolerance 1e-7; relTol 0.05; }
    p_rghFinal { $p_rgh; relTol 0; }
    "U.*" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-6; relTol 0; }
}
PIMPLE
{
    momentumPredictor no;
    nOuterCorrectors 1;
    nCorrectors 3;
    nNonOrthogonalCorrectors 0;
    correctPhi yes;
    moveMeshOuterCorrectors no;
    pRefPoint (0.5 0.55 0.05);  // in the gas: the closed tank needs a pressure level
    pRefValue 0;
}
relaxationFactors { equations { ".*" 1; } }
DICT
} > system/fvSolution

{ header dictionary setFieldsDict; cat <<DICT
defaultFieldValues (volScalarFieldValue alpha.water 0);
regions ( boxToCell { box (-1 -1 -1) (2 $depth 1); fieldValues (volScalarFieldValue alpha.water 1); } );
DICT
} > system/setFieldsDict

{ header dictionary topoSetDict; cat <<DICT
actions
(
    { name leftSet; type cellSet; action new; source boxToCell; box (-1 -1 -1) (0.02 1 1); }
    { name leftBand; type cellZoneSet; action new; source setToCellZone; set leftSet; }
    { name rightSet; type cellSet; action new; source boxToCell; box ($(awk -v l=$l 'BEGIN{print l-0.02}') -1 -1) (2 1 1); }
    { name rightBand; type cellZoneSet; action new; source setToCellZone; set rightSet; }
);
DICT
} > system/topoSetDict

{ header dictionary dynamicMeshDict; cat <<DICT
dynamicFvMesh dynamicMotionSolverFvMesh;
motionSolverLibs ("libfvMotionSolvers.so");
motionSolver solidBody;
solidBodyMotionFunction oscillatingLinearMotion;
oscillatingLinearMotionCoeffs { amplitude ($amplitude 0 0); omega $sigma; }
DICT
} > constant/dynamicMeshDict

{ header uniformDimensionedVectorField g; cat <<'DICT'
dimensions [0 1 -2 0 0 0 0];
value (0 -9.81 0);
DICT
} > constant/g

{ header dictionary transportProperties; cat <<DICT
phases (water air);
water { transportModel Newtonian; nu 1e-06; rho 1000; }
air { transportModel Newtonian; nu 1.48e-05; rho $air_density; }
sigma 0;
DICT
} > constant/transportProperties

{ header dictionary turbulenceProperties; echo 'simulationType laminar;'; } > constant/turbulenceProperties

{ header volScalarField alpha.water; cat <<'DICT'
dimensions [0 0 0 0 0 0 0];
internalField uniform 0;
boundaryField { walls { type zeroGradient; } frontAndBack { type empty; } }
DICT
} > 0/alpha.water
{ header volVectorField U; cat <<DICT
dimensions [0 1 -1 0 0 0 0];
internalField uniform ($u0 0 0);
boundaryField { walls { type movingWallVelocity; value uniform ($u0 0 0); } frontAndBack { type empty; } }
DICT
} > 0/U
{ header volScalarField p_rgh; cat <<'DICT'
dimensions [1 -1 -2 0 0 0 0];
internalField uniform 0;
boundaryField { walls { type fixedFluxPressure; value uniform 0; } frontAndBack { type empty; } }
DICT
} > 0/p_rgh

blockMesh > log.blockMesh 2>&1
topoSet > log.topoSet 2>&1
setFields > log.setFields 2>&1
/usr/bin/time -f "%U %S %e" -o time.txt interFoam > log.interFoam 2>&1
awk '{ printf "%.3f\n", $1 + $2 }' time.txt > cpu_seconds
steps=$(grep -c '^Time = ' log.interFoam)
echo "$steps" > steps
echo "$nx $nz" > grid
echo "$air_density" > air_density
echo "$max_co" > max_co
echo "$max_delta_t" > max_delta_t
/usr/bin/python3 "$here/interfoam_elevation.py" . "$depth" 0.02 "$thickness" > elevation.csv
echo "interFoam ${nx}x${nz}: $steps steps, $(cat cpu_seconds) s CPU ($(cut -d' ' -f3 time.txt) s wall)"
