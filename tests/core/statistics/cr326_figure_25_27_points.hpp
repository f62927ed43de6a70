#pragma once
// CR-326's printed response points at 70 s, profile 1, 1st bending (eta1): the MAX/MIN lists
// of Fig. 25 (instantaneous immersion, II) and Fig. 27 (penetration with lift growth, PWLG), as
// altitude (m) and generalized coordinate. Shared by the ratio-table and pairing tests.

#include <vector>

namespace aeroresp::testing {

inline const std::vector<double> kFig25Altitude = {8650,  9013,  9150,  9338,  9550,  9800,  10100, 10300,
                                            10413, 10588, 10800, 10975, 11213, 11375, 11488, 11725,
                                            11763, 12138, 12363, 12625, 12925, 13200, 13575, 13713};
inline const std::vector<double> kFig25Value = {
    1.4404573e-02, 1.6436338e-02, 1.5637597e-02, 1.7740874e-02, 1.4863462e-02, 1.7691638e-02,
    1.4604546e-02, 1.7447110e-02, 1.6632714e-02, 1.8907347e-02, 1.4053984e-02, 1.6250993e-02,
    1.3777776e-02, 1.4129932e-02, 1.3703871e-02, 1.5146002e-02, 1.5128871e-02, 2.1379113e-02,
    1.9267983e-02, 2.2913437e-02, 1.9371118e-02, 2.0593875e-02, 1.9190341e-02, 2.0111562e-02};
inline const std::vector<double> kFig27Altitude = {8650,  9013,  9150,  9350,  9550,  9800,  10100, 10300,
                                            10413, 10588, 10800, 10963, 11213, 11363, 11488, 11713,
                                            11763, 12138, 12363, 12625, 12925, 13200, 13575, 13725};
inline const std::vector<double> kFig27Value = {
    1.4236685e-02, 1.6253431e-02, 1.5516338e-02, 1.7583695e-02, 1.4879114e-02, 1.7586579e-02,
    1.4719502e-02, 1.7422382e-02, 1.6598139e-02, 1.8822923e-02, 1.4252848e-02, 1.6313982e-02,
    1.3918215e-02, 1.4252233e-02, 1.3826443e-02, 1.5162708e-02, 1.5131807e-02, 2.1063884e-02,
    1.9139434e-02, 2.2622252e-02, 1.9387416e-02, 2.0582911e-02, 1.9290858e-02, 2.0205618e-02};

}  // namespace aeroresp::testing
