// Rendering into an existing image and moving the Robossis scene do not allocate.
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

#include "robossis/imaging/fluoroscopy_render.hpp"
#include "robossis/imaging/robossis_xray_scene.hpp"

namespace {

TEST(ImagingNoAlloc, RenderAndSetPose) {
  const auto model = robossis::make_robossis_model<double>();
  robossis::RobossisXrayScene s(model);
  robossis::CArm c = s.make_carm(robossis::CArmView::kAp, 96);
  robossis::FluoroImage img;
  robossis::render_fluoroscopy(s.scene(), c, img);  // sizes the image once
  EXPECT_GT(robossis::test::count_allocations([] {
    int* volatile p = new int(1);
    delete p;
  }), 0);  // the counter works
  robossis::Pose X = model.home();
  const long n = robossis::test::count_allocations([&] {
    for (int k = 0; k < 3; ++k) {
      X.position.x() += 0.001;
      s.set_pose(X);
      c.set_angles(0.1 * k, 0.0);
      robossis::render_fluoroscopy(s.scene(), c, img);
    }
  });
  EXPECT_EQ(n, 0);
}

}  // namespace
