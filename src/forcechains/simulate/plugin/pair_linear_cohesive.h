/* pair_style linear/cohesive: the contact law of docs/model.md in one neighbour loop.

   For a pair at centre distance r, with r_mid = (r_rep + r_cut) / 2 and h = r_cut - r_mid,
   the normal force F (positive = repulsive) and the energy U (U(r_cut) = 0, F = -dU/dr) are

     r <= r_rep          F = K_rep (r_rep - r)     U = K_rep (r_rep - r)^2 / 2 - K_att h^2
     r_rep < r <= r_mid  F = -K_att (r - r_rep)    U = K_att (r - r_rep)^2 / 2 - K_att h^2
     r_mid < r <= r_cut  F = -K_att (r_cut - r)    U = -K_att (r_cut - r)^2 / 2
     r > r_cut           F = 0                     U = 0

   The force expressions are those of forcechains.model.contact.force, operation for
   operation. Input:  pair_style linear/cohesive
                      pair_coeff I J K_rep K_att r_rep r_cut   (r_cut >= r_rep >= 0)
   The pair's cutoff is r_cut when K_att > 0, else r_rep. */
#ifndef FORCECHAINS_PAIR_LINEAR_COHESIVE_H
#define FORCECHAINS_PAIR_LINEAR_COHESIVE_H

#include "pair.h"

namespace LAMMPS_NS {

class PairLinearCohesive : public Pair {
 public:
  PairLinearCohesive(class LAMMPS *);
  ~PairLinearCohesive() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;

  /* F(r) and U(r) of the pair types (itype, jtype); the loop asks for U only when an
     energy is tallied. */
  double force_of(int itype, int jtype, double r) const;
  double energy_of(int itype, int jtype, double r) const;

 protected:
  double **k_rep, **k_att, **r_rep, **r_mid, **r_cut, **u_bond, **cut;
  void allocate();
};

}  // namespace LAMMPS_NS

#endif
