// The temperature and momentum schedules (models/training_schedule.h).
#include <doctest/doctest.h>

#include "models/rbm.h"
#include "models/training_schedule.h"

using namespace tdbn;

TEST_CASE("temperature and momentum schedules follow the reference scheme") {
    TrainingSchedule s;
    CHECK(s.temperature(0) == doctest::Approx(0.99));
    CHECK(s.temperature(9) == doctest::Approx(0.99));
    CHECK(s.temperature(10) == doctest::Approx(0.99 * 0.99));
    CHECK(s.temperature(199) == doctest::Approx(std::pow(0.99, 20)));
    CHECK(s.momentum(5) == 0.0f);
    CHECK(s.momentum(6) == doctest::Approx(0.9));
}
