#include "core/particle_store.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>
#include <vector>

using namespace wetdem;

TEST_CASE("Packing a particle and unpacking it into a new slot reproduces every migrated field", "[core]")
{
    ParticleStore store;
    store.add_owned(42, Vec3(1, 2, 3), Vec3(4, 5, 6), Vec3(7, 8, 9), 0.5, 2.0, 0.2, 1e-9);
    std::vector<std::byte> buf;
    store.pack(0, on_migrate, buf);
    REQUIRE(buf.size() == ParticleStore::bytes_per_particle(on_migrate));

    ParticleStore other;
    other.add_owned(7, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 1.0, 1.0, 1.0);
    const std::size_t end = other.unpack_new_owned(on_migrate, buf.data(), 0);
    REQUIRE(end == buf.size());
    REQUIRE(other.num_owned() == 2);
    CHECK(other.gid[1] == 42);
    CHECK(other.x[1] == Vec3(1, 2, 3));
    CHECK(other.omega[1] == Vec3(7, 8, 9));
    CHECK(other.film[1] == 1e-9);
}

TEST_CASE("Compacting and permuting owned particles keeps each particle's fields together", "[core]")
{
    ParticleStore store;
    for (int k = 0; k < 5; ++k) store.add_owned(100 + k, Vec3(k, 0, 0), Vec3::Zero(), Vec3::Zero(), 1.0 + k, 1.0, 1.0);
    store.compact_owned({1, 0, 1, 0, 1});
    REQUIRE(store.num_owned() == 3);
    CHECK(store.gid[1] == 102);
    CHECK(store.radius[2] == 5.0);
    store.permute_owned({2, 0, 1});
    CHECK(store.gid[0] == 104);
    CHECK(store.x[0].x() == 4.0);
    CHECK(store.gid[2] == 102);
}

TEST_CASE("Permuting owned particles in place follows every cycle of the order, and refuses an order that is no permutation", "[core]")
{
    // order with a 3-cycle (0 1 4), a 2-cycle (2 6), fixed points 3 and 5, and a 1-element tail 7
    const std::vector<std::size_t> order{1, 4, 6, 3, 0, 5, 2, 7};
    ParticleStore store;
    for (std::size_t k = 0; k < order.size(); ++k) {
        store.add_owned(100 + k, Vec3(double(k), 0, 0), Vec3::Zero(), Vec3::Zero(), 1.0 + double(k), 1.0, 1.0);
        store.film[k] = double(k);
    }
    store.permute_owned(order);
    for (std::size_t k = 0; k < order.size(); ++k) {
        INFO("slot " << k);
        CHECK(store.gid[k] == 100 + order[k]);
        CHECK(store.x[k].x() == double(order[k]));
        CHECK(store.radius[k] == 1.0 + double(order[k]));
        CHECK(store.film[k] == double(order[k]));
    }
    CHECK_THROWS_AS(store.permute_owned({1, 1, 0, 3, 4, 5, 6, 7}), std::logic_error);
    CHECK_THROWS_AS(store.permute_owned({8, 0, 1, 2, 3, 4, 5, 6}), std::logic_error);
}

TEST_CASE("Every field of the registry is saved in checkpoints, and the policies nest as the halo and migration need", "[core]")
{
    // core/particle_fields.hpp: a migrating particle carries everything a ghost is made of, a ghost
    // update sends a part of that, and a checkpoint keeps every field (a restart must continue exactly)
    ParticleStore{}.for_each_field(0, [&](const FieldInfo& f, const auto&) {
        INFO(f.name);
        CHECK((f.policies & in_checkpoint) != 0);
        if (f.policies & on_ghost_update) CHECK((f.policies & on_ghost_create) != 0);
        if (f.policies & on_ghost_create) CHECK((f.policies & on_migrate) != 0);
    });
    CHECK(ParticleStore::bytes_per_particle(on_ghost_update) == 3 * sizeof(Vec3) + sizeof(double));
    CHECK(ParticleStore::bytes_per_particle(0) == ParticleStore::bytes_per_particle(in_checkpoint));
}

TEST_CASE("A new particle slot starts with every field zero", "[core]")
{
    ParticleStore store;
    store.resize_owned(2);
    REQUIRE(store.num_owned() == 2);
    CHECK(store.force[1] == Vec3::Zero());
    CHECK(store.x_at_build[1] == Vec3::Zero());
    CHECK(store.film[1] == 0.0);
}
