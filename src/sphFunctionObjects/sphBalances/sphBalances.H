/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::sphBalances

Group
    grpSphFunctionObjects

Description
    Volume, mass and energy balances of the fluid particles of an SPH cloud,
    written as a time series: one row per execution (the function object's
    writeControl / writeInterval, as for OpenFOAM's own function objects;
    default every time step).

    With the particle volume DeltaV_i (the cloud's particleVolume: eq. 12 of
    the mixture, m/rho single-phase) times the mesh thickness in the empty
    directions of a 2D (1D) mesh, alpha_i its sediment fraction (0 without
    sediment), rho^f_i its water density, u_i its (water) velocity, u^s_i
    its sediment velocity and rho^s the grain density:

        waterVolume     = sum (1 - alpha_i) DeltaV_i
        waterMass       = the cloud's waterMass()
                          = sum (1 - alpha_i) rho^f_i DeltaV_i
                          (sum m_i for a single-phase cloud)
        sedimentVolume  = the cloud's sedimentVolume() = sum alpha_i DeltaV_i
        sedimentMass    = rho^s sedimentVolume
        kineticWater    = 1/2 sum (1 - alpha_i) rho^f_i DeltaV_i |u_i|^2
        kineticSediment = 1/2 sum rho^s alpha_i DeltaV_i |u^s_i|^2
        potential       = sum m_i |g| z_i,  z_i = -g.(x_i - referencePoint)/|g|,
                          m_i = ((1 - alpha_i) rho^f_i + alpha_i rho^s) DeltaV_i
        total           = kineticWater + kineticSediment + potential

    in SI units (m^3, kg, J; in 2D for the mesh's thickness).  The elastic
    energy of the weakly compressible water and the energy dissipated are
    not included: total is the mechanical energy of the particles.

    Writes postProcessing/<name>/<startTime>/sphBalances.dat with the
    columns Time and the quantities above, in that order.

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        balances
        {
            type            sphBalances;
            libs            (sphFunctionObjects);
            cloud           sphCloud;       // default sphCloud
            referencePoint  (0 0 0);        // default: origin, z = 0 there
            writeControl    timeStep;       // OpenFOAM's controls
            writeInterval   10;
        }
    }
    \endverbatim

SourceFiles
    sphBalances.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphBalances_H
#define functionObjects_sphBalances_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "FixedList.H"
#include "point.H"

namespace Foam
{
namespace functionObjects
{

class sphBalances
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    //- The quantities, in the column order
    enum quantity
    {
        waterVolume, waterMass, sedimentVolume, sedimentMass,
        kineticWater, kineticSediment, potential, total, nQuantities
    };

    //- Their column names
    static const FixedList<word, nQuantities> quantityNames;


private:

    // Private Data

        //- Name of the SPH cloud
        word cloudName_;

        //- Height zero of the potential energy
        point referencePoint_;


    // Private Member Functions

        void writeFileHeader(Ostream& os);


public:

    //- Runtime type information
    TypeName("sphBalances");


    // Constructors

        sphBalances
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~sphBalances() = default;


    // Member Functions

        //- The balances of the cloud's current state
        FixedList<scalar, nQuantities> balances() const;

        virtual bool read(const dictionary& dict);

        virtual bool execute();

        //- Compute the balances and write a row
        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif
