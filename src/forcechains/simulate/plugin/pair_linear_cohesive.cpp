/* pair_style linear/cohesive (see pair_linear_cohesive.h for the law and the input). */
#include "pair_linear_cohesive.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "lammpsplugin.h"
#include "memory.h"
#include "neigh_list.h"

#include <cmath>

using namespace LAMMPS_NS;

PairLinearCohesive::PairLinearCohesive(LAMMPS *lmp) : Pair(lmp)
{
  writedata = 0;
  restartinfo = 0;  // the input states the law again after read_restart
  single_enable = 1;
}

PairLinearCohesive::~PairLinearCohesive()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(k_rep);
    memory->destroy(k_att);
    memory->destroy(r_rep);
    memory->destroy(r_mid);
    memory->destroy(r_cut);
    memory->destroy(u_bond);
    memory->destroy(cut);
  }
}

double PairLinearCohesive::force_of(int itype, int jtype, double r) const
{
  const double rr = r_rep[itype][jtype];
  if (r <= rr) return k_rep[itype][jtype] * (rr - r);
  if (r <= r_mid[itype][jtype]) return -k_att[itype][jtype] * (r - rr);
  return -k_att[itype][jtype] * (r_cut[itype][jtype] - r);
}

double PairLinearCohesive::energy_of(int itype, int jtype, double r) const
{
  const double rr = r_rep[itype][jtype];
  if (r <= rr) return 0.5 * k_rep[itype][jtype] * (rr - r) * (rr - r) - u_bond[itype][jtype];
  const double ka = k_att[itype][jtype];
  if (r <= r_mid[itype][jtype]) return 0.5 * ka * (r - rr) * (r - rr) - u_bond[itype][jtype];
  const double rc = r_cut[itype][jtype];
  return -0.5 * ka * (rc - r) * (rc - r);
}

void PairLinearCohesive::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xtmp = x[i][0];
    const double ytmp = x[i][1];
    const double ztmp = x[i][2];
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      const double delx = xtmp - x[j][0];
      const double dely = ytmp - x[j][1];
      const double delz = ztmp - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      if (rsq >= cutsq[itype][jtype]) continue;

      const double r = sqrt(rsq);
      const double fpair = factor_lj * force_of(itype, jtype, r) / r;
      f[i][0] += delx * fpair;
      f[i][1] += dely * fpair;
      f[i][2] += delz * fpair;
      if (newton_pair || j < nlocal) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
      }
      if (evflag) {
        const double evdwl = eflag ? factor_lj * energy_of(itype, jtype, r) : 0.0;
        ev_tally(i, j, nlocal, newton_pair, evdwl, 0.0, fpair, delx, dely, delz);
      }
    }
  }
  if (vflag_fdotr) virial_fdotr_compute();
}

void PairLinearCohesive::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 1; i < n; i++)
    for (int j = i; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(k_rep, n, n, "pair:k_rep");
  memory->create(k_att, n, n, "pair:k_att");
  memory->create(r_rep, n, n, "pair:r_rep");
  memory->create(r_mid, n, n, "pair:r_mid");
  memory->create(r_cut, n, n, "pair:r_cut");
  memory->create(u_bond, n, n, "pair:u_bond");
  memory->create(cut, n, n, "pair:cut");
}

void PairLinearCohesive::settings(int narg, char ** /*arg*/)
{
  if (narg != 0) error->all(FLERR, "pair_style linear/cohesive takes no arguments, got {}", narg);
}

void PairLinearCohesive::coeff(int narg, char **arg)
{
  if (narg != 6)
    error->all(FLERR, "pair_coeff I J K_rep K_att r_rep r_cut for linear/cohesive: got {} arguments",
               narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const double kr = utils::numeric(FLERR, arg[2], false, lmp);
  const double ka = utils::numeric(FLERR, arg[3], false, lmp);
  const double rr = utils::numeric(FLERR, arg[4], false, lmp);
  const double rc = utils::numeric(FLERR, arg[5], false, lmp);
  if (kr < 0.0 || ka < 0.0)
    error->all(FLERR, "linear/cohesive: K_rep = {} and K_att = {} must be >= 0", kr, ka);
  if (rr < 0.0 || rc < rr)
    error->all(FLERR, "linear/cohesive: r_rep = {} and r_cut = {} need 0 <= r_rep <= r_cut", rr, rc);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      k_rep[i][j] = kr;
      k_att[i][j] = ka;
      r_rep[i][j] = rr;
      r_cut[i][j] = rc;
      r_mid[i][j] = 0.5 * (rr + rc);
      const double h = rc - r_mid[i][j];
      u_bond[i][j] = ka * h * h;
      cut[i][j] = ka > 0.0 ? rc : rr;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "linear/cohesive: pair_coeff {} {} sets no type pair", arg[0], arg[1]);
}

double PairLinearCohesive::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "linear/cohesive: no pair_coeff for types {} {} (no mixing rule)", i, j);
  k_rep[j][i] = k_rep[i][j];
  k_att[j][i] = k_att[i][j];
  r_rep[j][i] = r_rep[i][j];
  r_mid[j][i] = r_mid[i][j];
  r_cut[j][i] = r_cut[i][j];
  u_bond[j][i] = u_bond[i][j];
  cut[j][i] = cut[i][j];
  return cut[i][j];
}

double PairLinearCohesive::single(int /*i*/, int /*j*/, int itype, int jtype, double rsq,
                                  double /*factor_coul*/, double factor_lj, double &fforce)
{
  if (rsq >= cutsq[itype][jtype]) {
    fforce = 0.0;
    return 0.0;
  }
  const double r = sqrt(rsq);
  fforce = factor_lj * force_of(itype, jtype, r) / r;
  return factor_lj * energy_of(itype, jtype, r);
}

static Pair *linear_cohesive_creator(LAMMPS *lmp)
{
  return new PairLinearCohesive(lmp);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  plugin.version = static_cast<LAMMPS *>(lmp)->version;  // built against this wheel's headers
  plugin.style = "pair";
  plugin.name = "linear/cohesive";
  plugin.info = "forcechains: piecewise-linear repulsive/cohesive contact law, one pass";
  plugin.author = "The forcechains authors";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &linear_cohesive_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);
}
