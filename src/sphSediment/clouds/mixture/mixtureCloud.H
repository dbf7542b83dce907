/*---------------------------------------------------------------------------*\
  sphSedimentFoam: SPH water-sediment mixture model for OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::SPH::mixtureCloud

Description
    The reference paper's two-phase water-sediment mixture cloud (section 4;
    doc/model.md §7, §8; eq. 19 as read in §8.6).  One set of particles
    moves with the water velocity u^f; each carries the sediment volume
    fraction alpha^s, the sediment velocity u^s and the water density rho^f.

    Rates of fluid particle a (b: neighbours, V_b = DeltaV_b of eq. 12):
      (16) d(alpha^f rho^f)/dt = alpha^f rho^f sum V_b (u^f_a - u^f_b).gradW,
           integrated as rho^f with
           drho^f/dt = rho^f [C_a + (dalpha^s/dt)/alpha^f]
      (17) du^f/dt = -1/rho^f sum V_b (P_a + P_b) gradW
                     + Theta^f/alpha^f + g - beta/(alpha^f rho^f)(u^f - u^s)
      (18) dalpha^s/dt = alpha^s sum V_b (u^s_a - u^s_b).gradW
                     - sum V_b (alpha^s_a - alpha^s_b)(u^f_a - u^s_a).gradW
      (19) du^s/dt = -1/rho^s sum V_b (P_a + P_b) gradW
                     - 1/(alpha^s_a rho^s) sum V_b (P^s_a + P^s_b) gradW
                     + 1/(alpha^s_a rho^s) sum V_b Theta^s_ab
                     + g + beta/(alpha^s rho^s)(u^f - u^s)
                     - sum V_b (u^s_a - u^s_b)[(u^f_a - u^s_a).gradW]
    with beta twoPhaseEulerFoam's drag coefficient (K_paper alpha^s alpha^f),
    Theta^f the selected water viscous term, Theta^s_ab the sediment shear
    stress term (Cleary's variable-viscosity form with the harmonic mean of
    mu^s, from the selected sediment stress model), P^s its normal stress.

    Contact stresses at a free face of the grain skeleton: the P^s and
    tau^s terms are divided by the particle's own alpha^s_a (where they
    act alpha^s_a >= alphaMinFriction, bounded away from 0), as in eq. 19:
    the pair force on the grains, -V_a V_b (P^s_a + P^s_b) gradW, is
    antisymmetric, and next to clear water the sum keeps the outward push
    of the step of P^s at the face (the pair mean 2/(alpha^s_a + alpha^s_b)
    used before cancelled it: doc/model.md §8.7; test/mixture "[face]").

    Diluted sediment beside the skeleton (dilutedContact none | reaction;
    default none: nothing evaluated).  With reaction a diluted particle a
    (0 < alpha^s_a < alphaMinFriction) takes the reactions of its skeleton
    neighbours' pair forces,
        du^s_a/dt += -1/(alphaMinFriction rho^s)
                      sum_{b: alpha^s_b >= alphaMinFriction} V_b (P^s_a +
                      P^s_b) grad_a W_ab
    (the analogue of twoPhaseEulerFoam's pPrime snGrad(alpha1) face flux;
    no reaction on clear water, from walls or between diluted particles,
    no shear term, explicit: doc/model.md §8.7).

    Regularisations (doc/model.md §9), all stated here:
    - the grain skeleton's strain rate (for mu^s) is taken over the
      neighbours whose grains touch, and the walls, with a first-order
      gradient correction: a clear-water neighbour's u^s is the settling
      velocity of a grain it does not hold;
    - the contact stress terms (P^s, tau^s) act on the sediment of a
      particle only where alpha^s >= alphaMinFriction (grains in contact,
      where the compaction law starts); a clear-water particle next to the
      bed feels no push from it (with dilutedContact reaction a diluted
      particle takes the reaction of its skeleton neighbours' pairs,
      above);
    - the drag term divides beta by max(alpha^s, residualAlpha); for
      alpha^s -> 0 the sediment velocity then relaxes to the water velocity
      plus the settling slip;
    - alpha^s is clipped to [0, alphaMax] after each update (the clipped
      volume is counted and reported).

    Drag and sediment shear (dragIntegration implicit, the default): the
    drag exchange between u^f and u^s and the sediment shear term, split as
    sum_b k_ab (u^s_b - u^s_a) with k_ab >= 0 (Cleary's form), are taken by
    backward Euler in (u^f_a, u^s_a) -- a 2 x 2 solve per particle,
    L-stable, so neither fine grains nor a large quasi-static sediment
    viscosity limit the time step (doc/model.md §8.9).  dragIntegration
    explicit integrates both explicitly and adds dt <= 0.5/lambda (drag,
    lambda = beta/(alpha^f rho^f) + beta/(alpha^s rho^s)) and
    dt <= 0.125 h^2/nu^s (sediment viscosity).

    Sediment conservation (sedimentConservation): "paper" integrates
    eq. (18), which is not antisymmetric between particles, so the total
    sediment volume sum alpha^s DeltaV drifts; "conservative" integrates each
    particle's sediment volume s_a = alpha^s_a DeltaV_a with a pairwise
    antisymmetric flux between fluid particles (none through walls),
        ds_a/dt = -DeltaV_a sum_b DeltaV_b 2 F_ab,
    which keeps the total to round-off and never takes sediment from a
    particle that has none, and keeps each particle's water mass m^f
    constant (alpha^s = s/DeltaV, rho^f = m^f/(DeltaV - s): sediment moving
    into a particle compresses its water).  With j_a = alpha^s_a
    (w_a.gradW), w = u^s - u^f:
    - sedimentFlux Godunov (the default): Godunov's flux of the Kynch
      sedimentation law, F_ab = min(j_a, j_b) if alpha^s_a < alpha^s_b,
      max(j_a, j_b) otherwise (ties by particle id): sediment drifting onto
      resting grains stops there;
    - sedimentFlux meanDrift: the upwind flux of the pair's mean drift
      (it over-compacts a packed particle under settling grains and
      liquefies a slumped slope: doc/model.md §8.5).
    Naming sedimentFlux with sedimentConservation paper is an error.

    Lithostatic initialisation (sedimentInitialisation lithostatic): every
    particle holding sediment gets the alpha^s at which the compaction law
    carries the submerged weight of the sediment above it in its lattice
    column, layer by layer from the column's top (layers t = dp thick):
        P^s(alpha_k) = (rho^s - rho^f)|g| t (sum_{j<k} alpha_j + alpha_k/2).
    Simplification: a column is taken as contiguous from its top (sediment
    below a gap counts the gap as sediment); doc/model.md §8.12.

    Contact packing (contactPacking): the compaction law P^s(alpha^s) is
    evaluated at
    - compressedWater (the default): the particle's alpha^s as it stands,
      s/(s + m^f/rho^f) -- its water compressed by the weakly compressible
      equation of state;
    - referenceWater: the packing of the particle's grains with its water
      brought back to the reference density rho0 at the same masses,
          alpha_c = alpha^s/(alpha^s + (1 - alpha^s) rho^f/rho0),
      so that a pore-pressure change moves the total stress and not the
      grains' contact stress (Terzaghi's effective stress; doc/model.md
      §11.1).
    With sedimentInitialisation lithostatic the lithostatic packing is then
    the packing at the reference water density.  Simplification: the water
    density of the particle itself, not a smoothed one.

    Walls: the wall boundary model sets the water state; the sediment state
    of a wall particle is extrapolated from the fluid like the pressure
    (alpha^s and mu^s by Shepard averages, P^s with the submerged-weight
    term alpha^s (rho^s - rho^f) g.r_wf), and u^s is mirrored (no-slip).

    Dilatancy (the "dilatancy" entry, dilatancyModel.H; with sedimentStress
    muI or muIv): each fluid particle carries the structural packing
    alpha_0 of its contact network (output packing.<sediment>), advanced at
        D alpha_0/Dt = -alpha^s |D| tan(psi)
    where alpha^s >= alphaMinFriction; the contact pressure is the
    compaction law of the elastic packing, P^s = P_c(alpha^s - alpha_0 +
    alphaMinFriction), the friction mu(J) + tan(psi) (doc/model.md §11.5).
    Simplification: alpha_0 stays with the particle (the water), not with
    the grains' drift.  No pore-pressure term is added: the mixture's
    continuity and drag give it.  Without a dilatancy none of this is
    allocated or evaluated.

    Dilatancy with porePressure consolidation (dilatancyModel.H): alpha_0
    stays; each particle carries the excess pore pressure p_e of the
    plastic volume change (output porePressureExcess.<sediment>),
        D p_e/Dt = -M |D| tan(psi) + div(c_v grad p_e)
    (SPH Laplacian over the contact neighbours; p_e = 0 where alpha^s <
    alphaMinFriction, so a face beside clear water is drained; p_e <=
    P^s); the friction acts on P^s - p_e >= 0; dt <= 0.125 h^2/max c_v.
    Derivation, simplifications: doc/model.md §11.

    Acoustic step limit (soundSpeed): dt <= CFL h/(c + |u|max), c the
    fastest linear wave of the mixture's equations as the cloud integrates
    them (drag-free, about a uniform state at rest, a = alpha/(1 - alpha),
    r = rho^f/rho^s, c_s^2 = K/rho^s, K = dP^s/dalpha^s):
        c^2 = T/2 + sqrt(T^2/4 - c0^2 c_s^2),  T = c0^2 (1 + r a) + c_s^2,
    the largest over the fluid particles.  The drag only slows the waves
    (sub-characteristic).  Derivation, the discrete modes and the
    comparison with c0 + c_s: doc/model.md §5.4, doc/notes/steplimit.md.
    Simplifications: c0 is the water's reference sound speed; |u|max is
    the water velocity's.

    Unsaturated pore state (poreWater unsaturated; default saturated, in
    which case nothing below is allocated or evaluated and the cloud runs
    bitwise as without it).  A particle flagged by the field
    unsaturated.<sediment> of the start time (1: unsaturated, 0:
    saturated; setFields; other values are an error; a particle without
    sediment is free water and always saturated) starts with air in its
    pores (a dry barrier dam):
    - its water starts at rho0, p = 0, then follows the held water's
      equation of state of its pore-volume change (undrained);
    - its pore water moves with its grains (u^f = u^s: no seepage, no
      buoyancy), the 2 x 2 drag solve replaced by the mixture's momentum
          (m^f + m^s (1 + r)) u = m^f A^f + m^s A^s;
    - the lithostatic start carries its bulk weight,
          P^s(alpha_k) = |g| t [(rho^s - rho^f)(sum_{j<k} alpha_j
                         + alpha_k/2) + rho^f (k + 1/2)];
      contactPacking referenceWater does not apply to it;
    - it wets by a sharp Green-Ampt front: a wetting progress omega_a,
          d omega_a/dt = max_b v_ab/l_ab,
          v_ab = (k_a/alpha^f_a) max(0, h_b - z_a)/(L_b + l_ab),
          l_ab = max(|r_ab|, dp)   (greenAmptFront.H),
      over its saturated neighbours b (h_b the piezometric head, L_b the
      wetted length: the shortest path from the free water through
      saturated particles inside the sand, L_a = min_b (L_b + l_ab), 0 in
      free water; k_a = (alpha^f_a)^2 rho0 |g|/beta(alpha^s_a, 0) the
      conductivity of the cloud's own drag law); the rate is evaluated for
      every particle unsaturated now or at the start of the step;
      leapfrog and Verlet carry the rate and the wetted length of the
      last evaluation (not the schemes' combination of two) and a written
      state holds them; at omega = 1 the particle is saturated, keeping
      its sediment volume and water mass (both conserved to round-off).
    Why each choice, the lattice solution and the measured defects of the
    earlier rules: doc/model.md §8.13, doc/notes/unsat.md, wet.md, wet2.md.
    Simplifications, all named: the held water is the whole pore water; it
    is undrained (about +-1.5 kPa of suction or pressure in a dry heap at
    rest: an apparent cohesion a drained dry sand would not have; the air
    is not modelled); no suction head in the front, no partial
    saturation; the front's rate is the largest over the neighbours; no
    density diffusion on an unsaturated particle's own density; the wall
    extrapolations are unchanged; the lithostatic start counts only the
    sediment's layers and each particle's rank uses its own state's law;
    a wetted particle's water keeps its density.
    Suction stress (suctionStress sigma_s [Pa], >= 0, default 0: off;
    poreWater unsaturated only): the apparent cohesion of a moist sand
    (Lu and Likos 2006): an unsaturated particle (omega < 1) in contact
    takes its friction at P^s + sigma_s, mu^s = viscosity(alpha^s, P^s +
    sigma_s, |D|); a wetted one has none.  One value for every unsaturated
    particle, in the friction only (doc/model.md §8.13).

    A scene without a sediment phase (phases (water);) allocates none of
    the sediment fields and runs exactly the single-phase engine.

    Particle shifting (particleShifting, sphCloud.H; mixtureCloudShifting.C):
    the shift moves particle a with everything it carries (s_a and m^f_a,
    or alpha^s in the paper form): no sediment or water is created, lost
    or clipped; u^f, u^s and rho^f are moved to the new point to first
    order like the single-phase cloud's, and where the corrected rho^f
    would take alpha^s = s/DeltaV above alphaMax, rho^f keeps its value
    (why not a Taylor or ALE-flux correction of alpha^s: doc/model.md §6).

Usage
    In constant/sphProperties (and the keywords of sphCloud):
    \verbatim
    cloudType       mixture;
    phases          (sediment water);   // or (water): water only
    sediment        { rho 2500; d 3e-4; alphaMax 0.6; }
    water           { rho 1000; nu 1e-6; }
    drag            { type GidaspowErgunWenYu; }
    sedimentStress  { type muI; mus 0.466; mu2 0.73; I0 0.28; }
    dilatancy       none;               // or { type PailhaPouliquen; }
                                        // (with muI or muIv)
    dragIntegration implicit;           // or explicit
    residualAlpha   1e-6;               // lower bound of alpha^s in the
                                        // divisions, (0, 0.1]
    sedimentConservation conservative;  // or paper (eq. 18 as printed)
    sedimentFlux    Godunov;            // or meanDrift (conservative form)
    sedimentInitialisation given;       // or lithostatic: alpha^s set to
                                        // the compaction that carries the
                                        // bed's submerged weight
    contactPacking  compressedWater;    // or referenceWater: P^s at the
                                        // packing with the water at rho0
    dilutedContact  none;               // or reaction: the skeleton's
                                        // contact pairs push the grains
                                        // of diluted neighbours too
    poreWater       saturated;          // or unsaturated: the particles
                                        // of unsaturated.<sediment> = 1
                                        // start with air in their pores
    suctionStress   0;                  // [Pa] >= 0, poreWater unsaturated
                                        // only: the unsaturated grains'
                                        // friction at P^s + suctionStress
    interfaceViscosity viscosityModel;  // or laminar: pairs across the
                                        // skeleton's surface take Morris's
                                        // laminar term (doc/model.md §3.4)
    turbulence      laminar;            // or { type Smagorinsky; Cs 0.12; }
    turbulentDispersion none;           // or { type SchmidtNumber; sigmaC 0.5; }
    \endverbatim

    Turbulent dispersion (turbulentDispersion, needs turbulence): the
    selected model's diffusivity D_t (nu_t/sigma_c) enters the sediment
    equation as div(D_t grad alpha^s), the SPH Laplacian
        sum_b V_b (D_a + D_b)(alpha^s_a - alpha^s_b) F r^2/(r^2 + 0.01 h^2)
    (times DeltaV_a in the conservative form: an antisymmetric flux) --
    the drift that the paper's S_US K nu_t grad(alpha^s) force terms give
    once balanced by the drag (see turbulentDispersionModel.H).
    Initial alpha^s comes from the field alpha.<sediment> of the start time.

SourceFiles
    mixtureCloud.C
    mixtureCloudIO.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_mixtureCloud_H
#define SPH_mixtureCloud_H

#include "singlePhaseCloud.H"
#include "phase.H"
#include "dragModel.H"
#include "sedimentStressModel.H"
#include "turbulentDispersionModel.H"

namespace Foam
{
namespace SPH
{

class mixtureCloud
:
    public singlePhaseCloud
{
public:

    //- How the drag exchange is integrated
    enum class dragIntegrationType { implicit, explicitEuler };
    static const Enum<dragIntegrationType> dragIntegrationNames;

    //- Which form of the sediment fraction equation is integrated
    enum class conservationType { paper, conservative };
    static const Enum<conservationType> conservationNames;

    //- The pairwise sediment flux of the conservative form
    enum class sedimentFluxType { meanDrift, Godunov };
    static const Enum<sedimentFluxType> sedimentFluxNames;

    //- The packing the compaction law is evaluated at
    enum class contactPackingType { compressedWater, referenceWater };
    static const Enum<contactPackingType> contactPackingNames;

    //- The contact stress on diluted sediment beside the skeleton
    //  (Description: dilutedContact)
    enum class dilutedContactType { none, reaction };
    static const Enum<dilutedContactType> dilutedContactNames;

    //- The pore state of the sediment at the start (Description)
    enum class poreWaterType { saturated, unsaturated };
    static const Enum<poreWaterType> poreWaterNames;

    //- The water's viscous term across the skeleton's surface
    //  (interfaceViscosity; doc/model.md §3.4): the viscosity model's on
    //  every pair (the default), or the laminar (Morris, nu) one on the
    //  pairs between a skeleton particle and one below alphaMinFriction
    enum class interfaceViscosityType { viscosityModel, laminar };
    static const Enum<interfaceViscosityType> interfaceViscosityNames;


private:

    // Private Data

        //- Phases; sediment is null in a water-only scene
        autoPtr<phase> water_;
        autoPtr<phase> sediment_;

        //- Models (sediment scenes only)
        autoPtr<dragModel> drag_;
        autoPtr<sedimentStressModel> stress_;
        autoPtr<turbulentDispersionModel> dispersion_;

        dragIntegrationType dragIntegration_;
        conservationType conservation_;
        sedimentFluxType sedimentFlux_;

        //- contactPacking referenceWater: the compaction law at the
        //  packing of the particle's grains with its water at rho0
        bool contactAtReferenceWater_;

        //- dilutedContact reaction: the grains of a particle below
        //  alphaMinFriction take the reaction of its skeleton neighbours'
        //  contact pairs
        bool dilutedReaction_;

        //- Lower bound of alpha^s in divisions
        scalar residualAlpha_;

        //- poreWater unsaturated: the suction stress sigma_s [Pa] of the
        //  unsaturated particles' friction (0: none, the default)
        scalar suctionStress_;

        //- interfaceViscosity laminar: the pairs across the skeleton's
        //  surface take the water's laminar viscous term (Morris, nu; plus
        //  the turbulence model's nu_t, which every pair has) in place of
        //  the viscosity model's (doc/model.md §3.4)
        bool laminarInterface_;


        // Sediment fields (allocated only with a sediment phase)

            scalarField alphaS_;
            vectorField Us_;
            scalarField V0_;        //!< Initial volume DeltaV0
            scalarField sedVol_;    //!< s = alpha^s DeltaV (conservative)
            scalarField waterMass_; //!< m^f = (1 - alpha^s) rho^f DeltaV,
                                    //   constant (conservative)

            scalarField dalphaSdt_;
            scalarField dsedVoldt_;
            vectorField dUsdt_;     //!< Non-drag sediment acceleration

            scalarField alphaS0_;
            vectorField Us0_;
            scalarField sedVol0_;

            // Dilatancy only: the structural packing alpha_0, its rate
            // and start value
            scalarField packing_;
            scalarField dpackingdt_;
            scalarField packing0_;

            // Dilatancy with porePressure consolidation only: the excess
            // pore pressure p_e, its rate, start value and the particle's
            // consolidation coefficient c_v
            scalarField poreExcess_;
            scalarField dporeExcessdt_;
            scalarField poreExcess0_;
            scalarField consolidationCoeff_;
            scalar maxConsolidationCoeff_ = 0;

            // swellingRatio only: the preconsolidation stress sigma'_c
            // (the largest effective stress carried) and its start value
            scalarField preconsolidation_;
            scalarField preconsolidation0_;

            // poreWater unsaturated only: the wetting progress omega (1:
            // saturated), its rate and start value, the wetted length L
            // and the L a particle gets when it is wetted
            scalarField wetting_;
            scalarField dwettingdt_;
            scalarField wetting0_;
            scalarField wetLength_;
            scalarField wetLengthNext_;

            // Per-evaluation work fields
            scalarField partialDensity_; //!< (1 - alpha^s) rho^f advanced
                                         //   (conservative)
            scalarField V_;         //!< DeltaV of eq. (12)
            scalarField Ps_;        //!< Sediment normal stress
            scalarField muS_;       //!< Sediment effective viscosity
            scalarField beta_;      //!< Drag coefficient
            scalarField shearRate_; //!< Implicit part of the sediment shear
                                    //   term, sum_b k_ab / rho^s [1/s]
            vectorField shearPull_; //!< Its explicit part,
                                    //   sum_b k_ab u^s_b / rho^s

        //- Diagnostics
        scalar clippedVolume_;
        //- The fastest acoustic mode over the fluid particles (soundSpeed)
        scalar maxSoundSpeed_;
        scalar maxNuS_;
        scalar maxDragRate_;

        //- maxSoundSpeed_, maxNuS_, maxDragRate_ at the start of the
        //  step (restored with the state after a failed check)
        FixedList<scalar, 3> closures0_;

        //- updateClosures' scratch: the fluid neighbours within the
        //  support and their kernel values of each wall particle w, from
        //  the first wall pass (the extrapolated sediment state) for the
        //  second (mu^s): at w's offset start[w] - start[nFluid] in the
        //  neighbour list, wallPairCount_[w - nFluid] of them
        labelList wallPairB_;
        scalarField wallPairW_;
        labelList wallPairCount_;

        //- updateClosures' team-wide values (largest wave speed^2,
        //  viscosity, drag rate, c_v; contact and diluted counts), reduced
        //  together: one barrier
        struct closureExtremes
        {
            scalar sound2 = 0, nu = 0, lambda = 0, cv = 0;
            label nContact = 0, nDiluted = 0;
        };
        teamReduction<closureExtremes> closureReduction_;

        //- advanceFields' scratch: u^f at the start of the predictor (the
        //  update overwrites u^f), each particle's clipped sediment volume
        //  (summed in index order after the region) and each thread's
        //  count of clipped particles
        vectorField ufStart_;
        scalarField clipped_;
        labelList clippedCounts_;

        //- This evaluation's particles lie in the x-y plane of a 2D case
        //  (one z; u^f, u^s, the walls' uWall and g without z component,
        //  exactly): the skeleton's strain rate and the compiled pair
        //  loops (the water terms' planar pass with the sediment and
        //  contact terms) then sum their x-y components only (bitwise the
        //  same; updateClosures)
        bool planarXY_ = false;


    // Private Member Functions

        //- Read the initial alpha^s at the particles, check its range
        void initialiseSediment();

        //- Read the sediment fields of the start time's restart state
        //  (mixtureCloudIO.C)
        void readSedimentState();

        //- Set alpha^s to the compaction that carries the submerged weight
        //  of the sediment above (column by column)
        void compactUnderOwnWeight();

        //- Dilatancy: alpha_0 from the initial alpha^s (and p_e = 0 with
        //  porePressure consolidation)
        void initialisePacking();

        //- porePressure consolidation: the drainage term of D p_e/Dt,
        //  div(c_v grad p_e) at fluid particle a (a neighbour pass)
        scalar poreExcessDrainage(const label a) const;

        //- porePressure consolidation: dP_c/dalpha^s of particle a's
        //  constrained modulus (sedimentStressModel::consolidationModulus)
        scalar consolidationModulus(const label a) const
        {
            return
                stress_->consolidationModulus
                (
                    contactPacking(a), Ps_[a], poreExcess_[a],
                    preconsolidation_.size() ? preconsolidation_[a] : 0
                );
        }

        //- The normal stress the friction law of particle a acts on: P^s,
        //  or the effective P^s - p_e >= 0 with porePressure consolidation
        scalar frictionPressure(const label a) const
        {
            return
                poreExcess_.size()
              ? max(Ps_[a] - poreExcess_[a], scalar(0))
              : Ps_[a];
        }

        //- The poreWater entry is unsaturated (FatalIOError for a word
        //  other than saturated or unsaturated)
        bool poreWaterUnsaturated() const;

        //- Read suctionStress (poreWater unsaturated only; FatalIOError
        //  if named otherwise, negative, or without a stress model)
        void readSuctionStress();

        //- Read interfaceViscosity (at construction) and check it
        void readInterfaceViscosity();

        //- interfaceViscosity laminar: du^f_a/dt corrected on the pairs
        //  across the skeleton's surface (after the pair loop)
        void addInterfaceViscosity(const label a);

        //- interfaceViscosity laminar: the Morris term of the pair with
        //  the water's nu minus the artificial term the pair loop added
        inline vector laminarForArtificial
        (
            const sphPair& pair,
            const scalar nu,
            const scalar eta2
        ) const;

        //- poreWater unsaturated: the flag field unsaturated.<sediment>,
        //  the unsaturated particles' water at rho0 and p = 0
        void initialisePoreState();

        //- True if fluid particle i has air in its pores (Description)
        bool unsaturated(const label i) const
        {
            return wetting_.size() && wetting_[i] < 1;
        }

        //- poreWater unsaturated: the wetting progress advanced from its
        //  start value; the particles that reach 1 are saturated
        void advanceWetting(const scalar dt, const bool fromOld);

        //- The packing whose compaction law value is P^s of particle i:
        //  alpha^s, or its elastic part alpha^s - alpha_0 +
        //  alphaMinFriction with a dilatancy
        scalar contactPacking(const label i) const
        {
            const scalar a =
                contactAtReferenceWater_ && !unsaturated(i)
              ? packingAtReferenceWater(alphaS_[i], rho_[i]/eos_->rho0())
              : alphaS_[i];
            return
                packing_.size()
              ? stress_->elasticPacking(a, packing_[i])
              : a;
        }

        //- The grains' volume fraction of a particle whose water, now at
        //  q = rho^f/rho0 times its reference density, is brought back to
        //  rho0 at the same masses: alpha/(alpha + (1 - alpha) q)
        static scalar packingAtReferenceWater
        (
            const scalar alpha,
            const scalar q
        )
        {
            return alpha/(alpha + (1 - alpha)*q);
        }

        //- The inverse: the volume fraction whose packing at the
        //  reference water density is alphaRef, alphaRef q/(1 - alphaRef
        //  + alphaRef q)
        static scalar packingAtWaterDensity
        (
            const scalar alphaRef,
            const scalar q
        )
        {
            return alphaRef*q/(1 - alphaRef + alphaRef*q);
        }

        //- The square of the fastest linear wave speed of a uniform
        //  mixture state without drag (Description: acoustic step limit):
        //  the larger root of c^4 - T c^2 + c0^2 c_s^2 = 0,
        //  T = c0^2 (1 + r alpha/(1 - alpha)) + c_s^2, r = rho^f/rho^s
        static scalar fastWaveSpeedSqr
        (
            const scalar c0Sqr,
            const scalar csSqr,
            const scalar alpha,
            const scalar r
        )
        {
            const scalar halfT =
                0.5*(c0Sqr*(1 + r*alpha/(1 - alpha)) + csSqr);
            return halfT + sqrt(max(halfT*halfT - c0Sqr*csSqr, scalar(0)));
        }

        //- DeltaV of particle i: eq. (12) (paper form), or the volume of
        //  its sediment plus its water, s + m^f/rho^f (conservative form)
        scalar volume(const label i) const;

        //- Conservative form: the sediment flux alpha^s w.gradW from a to b
        //  (w = u^s - u^f) of the pair, antisymmetric in (a, b); qa =
        //  w_a.gradW, which the pair loop has already (inlined there)
        inline scalar pairSedimentFlux
        (
            const label a,
            const label b,
            const scalar qa,
            const vector& gradW
        ) const;

        //- DeltaV of eq. (12) of particle i
        scalar paperVolume(const label i) const;

        //- Conservative form: s and m^f from alpha^s, rho^f and eq. (12)
        void setConservedAmounts();

        //- Conservative form: alpha^s and rho^f from the advanced s, m^f
        //  and partial water density; returns the sediment volume clipped
        scalar updateFromConservedAmounts(const label i);

        //- Per-particle closures: V, P^s, mu^s, beta; wall sediment state
        void updateClosures();

        //- Magnitude sqrt(2 D:D) of the deviatoric strain rate of the
        //  grain skeleton at fluid particle a: from the neighbours whose
        //  grains touch (and the walls) only, first-order corrected;
        //  planar: the x-y components only (planarXY_)
        scalar skeletonShearRate(const label a, const bool planar) const;

        //- Rates of fluid particle a with sediment: mixtureRatesWith for
        //  the scene's terms (fast: the conservative form without
        //  dispersion; alphaContact: the alpha^s from which the contact
        //  stresses act) and the particle's
        void mixtureRates
        (
            const label a,
            const bool fast,
            const scalar alphaContact
        );

        //- The rates with the pair loop compiled for the terms: Fast, the
        //  conservative form without turbulent dispersion, with (Stress)
        //  or without the contact stress terms of a; otherwise every term
        //  chosen at run time (Stress unused).  Clear: a holds no sediment
        //  (alpha^s_a = 0; Fast without Stress only), its side of the
        //  sediment-flux test compiled out.  Planar (Fast): the scene is
        //  2D in the x-y plane as its particles stand (planarXY_): the
        //  water terms' planar pass (singlePhaseCloud::sumWaterTerms) and
        //  the sediment, contact and shear terms' z components left out
        //  (+0 either way: sums of exact +-0 terms started at +0).  The
        //  same operations in the same order either way (bitwise equal);
        //  the compiled-out terms' sums no longer crowd the pair loop's
        //  registers
        //  Diluted (Fast without Stress): dilutedContact reaction and a
        //  holds sediment below alphaMinFriction, the reaction of its
        //  skeleton neighbours' contact pairs on its grains summed.
        template<bool Fast, bool Stress, bool Clear, bool Planar, bool Diluted>
        __attribute__((flatten)) void mixtureRatesWith(const label a);

        //- Advance u^f, u^s through the drag exchange from their start
        //  values (inside advanceFields' parallel region, element-wise)
        void advanceVelocities
        (
            const scalar dt,
            const UList<vector>& ufStart,
            const UList<vector>& usStart
        );


protected:

    // Protected Member Functions

        virtual void computeRates();
        //- Adds the copies of the sediment state
        virtual void storeOldFields();
        //- The fluid's updates through the drag exchange and of the
        //  sediment state, element-wise in advanceFields' region
        virtual void advanceFieldsShared(const scalar dt, const bool fromOld);
        //- Adds the sediment fields (mixtureCloudParallel.C)
        virtual void particleFields(particleFieldRefs& f);
        //- Adds the sediment rates and the implicit update's
        //  coefficients (drag, sediment shear)
        virtual void rateFields(rateFieldRefs& f);
        virtual void reorderFluid(const labelList& newToOld);
        virtual void compactFluid(const boolList& keep);
        virtual void collectOutputFields(particleWriter::fields& f) const;
        //- The fastest acoustic mode of the water and the grain skeleton
        //  over the fluid particles (at least c0; Description)
        virtual scalar soundSpeed() const;

        //- Particle shifting (mixtureCloudShifting.C): u^f, u^s and rho^f
        //  first-order Taylor corrected; the particle keeps its sediment
        //  volume s and water mass m^f (alpha^s = s/DeltaV follows the
        //  volume); a water-only scene: the single-phase correction
        virtual void correctShiftedFields
        (
            const vectorField& dr,
            const scalarField& V
        );

        // Robustness and restart (mixtureCloudIO.C)

            //- Adds: alpha^s and U^s finite, alpha^s in [0, alphaMax], the
            //  sediment rates finite
            virtual const char* particleFault(const label i) const;
            virtual void restoreOldState();
            virtual string describeParticle(const label i) const;
            virtual void accelerationTerms
            (
                const label a,
                wordList& names,
                List<vector>& terms
            ) const;
            virtual void writeStateFields
            (
                const fileName& dir,
                dictionary& state
            ) const;


public:

    //- Runtime type information
    TypeName("mixture");


    // Constructors

        mixtureCloud
        (
            const word& cloudName,
            const fvMesh& mesh,
            const dictionary& dict
        );


    //- Destructor
    virtual ~mixtureCloud() = default;


    // Member Functions

        //- True if the scene has a sediment phase
        bool hasSediment() const noexcept
        {
            return bool(sediment_);
        }

        //- The single-phase terms, drag and sediment stress
        virtual wordList activeTerms() const;

        const scalarField& alphaS() const noexcept { return alphaS_; }
        const vectorField& Us() const noexcept { return Us_; }
        const scalarField& Ps() const noexcept { return Ps_; }

        //- The structural packing alpha_0 (empty without a dilatancy)
        const scalarField& packing() const noexcept { return packing_; }

        //- The excess pore pressure p_e of porePressure consolidation
        //  (empty otherwise)
        const scalarField& poreExcess() const noexcept { return poreExcess_; }

        //- Write access to p_e: an initial excess pore pressure (tests;
        //  a layer loaded faster than it drains)
        scalarField& poreExcessRef() noexcept { return poreExcess_; }

        //- The preconsolidation stress sigma'_c of swellingRatio (empty
        //  otherwise)
        const scalarField& preconsolidation() const noexcept
        {
            return preconsolidation_;
        }

        //- The consolidation coefficient c_v of the last closure
        //  evaluation (porePressure consolidation; empty otherwise)
        const scalarField& consolidationCoeff() const noexcept
        {
            return consolidationCoeff_;
        }

        //- The sediment acceleration of the last rate evaluation without
        //  the drag and the sediment shear (which advanceVelocities takes
        //  implicitly): water pressure, contact pressure, g, advection
        const vectorField& dUsdt() const noexcept { return dUsdt_; }
        const phase& sediment() const { return *sediment_; }
        const phase& water() const { return *water_; }

        //- DeltaV of eq. (12) of fluid particle i (m/rho without sediment)
        virtual scalar particleVolume(const label i) const;

        //- Total sediment volume sum alpha^s DeltaV over fluid particles
        scalar sedimentVolume() const;

        //- Total water mass sum alpha^f rho^f DeltaV
        scalar waterMass() const;

        //- Sediment volume removed by clipping alpha^s to [0, alphaMax]
        scalar clippedVolume() const noexcept
        {
            return clippedVolume_;
        }

        //- Number of per-particle fields this cloud allocated beyond the
        //  single-phase engine's
        label nSedimentFields() const;

        //- The wetting progress omega (1 saturated; empty with poreWater
        //  saturated)
        const scalarField& wetting() const noexcept { return wetting_; }

        //- The suction stress sigma_s [Pa] (0 unless suctionStress named)
        scalar suctionStress() const noexcept { return suctionStress_; }

        //- interfaceViscosity laminar is on
        bool laminarInterface() const noexcept { return laminarInterface_; }

        //- The wetted length L (poreWater unsaturated; empty otherwise)
        const scalarField& wetLength() const noexcept { return wetLength_; }

        //- Number of fluid particles with air in their pores
        label nUnsaturated() const;

        virtual void storeOldState();
        virtual void advanceFields(const scalar dt, const bool fromOld);
        virtual scalar deltaT(const scalar maxDeltaT);
};


} // End namespace SPH
} // End namespace Foam

#endif
