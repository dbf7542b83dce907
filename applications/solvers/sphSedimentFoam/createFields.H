// The SPH settings of the case and the cloud they select

IOdictionary sphProperties
(
    IOobject
    (
        "sphProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

const word cloudName
(
    sphProperties.getOrDefault<word>("cloudName", "sphCloud")
);

autoPtr<SPH::sphCloud> cloudPtr
(
    SPH::sphCloud::New(cloudName, mesh, sphProperties)
);
SPH::sphCloud& sphParticles = cloudPtr.ref();
Info<< "Active terms: " << sphParticles.activeTerms() << nl << endl;

// Largest step allowed by the user, as in OpenFOAM's adjustable-time solvers
const scalar maxDeltaT
(
    runTime.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT)
);
