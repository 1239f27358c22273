"""What `import fewgrasp` promises: the C++ API's results with numpy arrays in and out."""
import subprocess

import numpy as np
import pytest

import fewgrasp as fg


@pytest.fixture(scope="module")
def data(dataset_dir):
    return fg.Dataset(dataset_dir)


@pytest.fixture(scope="module")
def policy(checkpoint):
    return fg.load_policy("igml_p", checkpoint=checkpoint, threads=1)


def test_shipped_policy_adapted_in_python_predicts_the_cpp_apis_maps(data, policy, dataset_dir, checkpoint,
                                                                     maps_reference, tmp_path):
    reference = tmp_path / "maps.npy"
    subprocess.run([maps_reference, str(dataset_dir), "test1", "0", "2", str(checkpoint), str(reference)], check=True)
    task = data.tasks("test1")[0]
    policy.adapt(data.support_set(task, 2))
    maps = policy.predict(data.load(task.query[0]).image)
    got, want = maps.to_array(), np.load(reference)
    assert got.shape == want.shape == (2, 9, 28, 28)
    assert got.dtype == np.float32
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-6)
    # Adaptation changed the maps: the comparison is not between two unadapted predictions.
    policy.reset()
    unadapted = policy.predict(data.load(task.query[0]).image).to_array()
    assert np.abs(unadapted - want).max() > 1e-3


def test_support_set_built_from_numpy_arrays_adapts_like_the_datasets(data, policy):
    task = data.tasks("test1")[0]
    query = data.load(task.query[0]).image
    policy.adapt(data.support_set(task, 1))
    from_dataset = policy.predict(query).to_array()

    shot = data.load(task.support[0])
    demos = []
    for branch in (0, 1):
        label = shot.target(branch)
        g = label.target_grasps[0].grasp
        demos.append(fg.Demonstration(fg.PlanarGrasp(g.x, g.y, g.angle_deg, g.width_px), mask=label.mask))
    image = fg.RgbdImage(shot.image.rgb, shot.image.depth, data.camera)
    policy.adapt(fg.SupportSet([fg.SupportExample(image, demos)]))
    np.testing.assert_allclose(policy.predict(query).to_array(), from_dataset, rtol=0, atol=1e-6)


def test_decoder_reads_maps_rebuilt_from_numpy_as_the_originals(data, policy):
    task = data.tasks("test1")[0]
    query = data.load(task.query[0]).image
    policy.adapt(data.support_set(task, 2))
    maps = policy.predict(query)
    decoder = fg.load_decoder("single", max_instances=3)
    direct = decoder.decode(maps, query)
    rebuilt = fg.GraspMaps.from_array(maps.to_array(), maps.image_size)
    again = decoder.decode(rebuilt, query)
    assert direct, "the adapted policy found no grasp at all"
    assert [(g.branch, g.pixel.x, g.pixel.y, g.pixel.angle_deg, g.pixel.width_px) for g in direct] == \
           [(g.branch, g.pixel.x, g.pixel.y, g.pixel.angle_deg, g.pixel.width_px) for g in again]
    assert {g.branch for g in direct} <= {0, 1}
    assert direct[0].robot.position.shape == (3,)


def test_dataset_reading_gives_images_labels_and_camera(data, dataset_dir):
    assert data.splits() == ["test1"]
    task = data.tasks("test1")[0]
    assert len(task.support) == 2 and len(task.query) == 2
    example = data.load(task.query[0])
    assert example.image.rgb.dtype == np.uint8 and example.image.rgb.shape == (data.camera.height, data.camera.width, 3)
    assert example.image.depth.dtype == np.float32 and 0.2 < float(np.median(example.image.depth)) < 2.0
    assert {example.target(0).object_id, example.target(1).object_id} == set(task.targets)
    assert example.target(0).mask.dtype == np.uint8 and example.target(0).mask.max() == 255
    assert fg.check_dataset(dataset_dir) == []


def test_evaluate_task_judges_every_query(data, policy):
    task = data.tasks("test1")[0]
    result = fg.evaluate_task(policy, data, task, 2, fg.load_decoder("single"))
    assert result.shots == 2 and len(result.examples) == 2
    assert result.successes == sum(e.success for e in result.examples)
    for e in result.examples:
        assert [b.status for b in e.branches][0] in {"correct", "no prediction", "position error", "angle error",
                                                     "width error", "confused"}


def test_judge_branch_applies_the_grid_metric():
    truth = fg.PlanarGrasp(100, 100, 30, 40)
    assert fg.judge_branch(fg.PlanarGrasp(110, 100, 40, 40), [truth], cell_px=16).correct
    far = fg.judge_branch(fg.PlanarGrasp(200, 100, 30, 40), [truth], cell_px=16)
    assert far.status == "position error" and far.position_error_cells == pytest.approx(100 / 16)
    assert fg.judge_branch(None, [truth], cell_px=16).status == "no prediction"


def test_planner_plans_a_decoded_grasp_the_same_way_twice(data, policy):
    task = data.tasks("test1")[0]
    query = data.load(task.query[0]).image
    policy.adapt(data.support_set(task, 2))
    grasp = fg.load_decoder("single").decode(policy.predict(query), query)[0]
    planner = fg.load_planner("ompl_ur5")
    a = planner.plan(grasp.robot, scene=query, approach_only=True, seed=5)
    b = planner.plan(grasp.robot, scene=query, approach_only=True, seed=5)
    assert a.status == b.status and a.reason == b.reason
    if a.ok:
        assert [leg["name"] for leg in a.legs] == [leg["name"] for leg in b.legs]
        for la, lb in zip(a.legs, b.legs):
            assert la["q"].shape[1] == 6
            np.testing.assert_array_equal(la["q"], lb["q"])
    else:
        assert a.reason


def test_wrong_arrays_are_refused_naming_dtype_and_shape(data):
    rgb = np.zeros((data.camera.height, data.camera.width, 3), np.uint8)
    depth = np.ones((data.camera.height, data.camera.width), np.float32)
    with pytest.raises(ValueError, match=r"rgb: got float64 of shape .*expected uint8 of shape \(H, W, 3\)"):
        fg.RgbdImage(rgb.astype(np.float64), depth, data.camera)
    with pytest.raises(ValueError, match=r"depth: got float32 of shape \(4,\)"):
        fg.RgbdImage(rgb, np.ones(4, np.float32), data.camera)
    with pytest.raises(fg.UsageError, match="camera is"):
        fg.RgbdImage(rgb[:10], depth[:10], data.camera)


def test_unknown_or_out_of_range_parameters_are_refused_naming_each(checkpoint):
    with pytest.raises(fg.ValidationError) as info:
        fg.load_policy("igml_p", checkpoint=checkpoint, threads=0, colour="red")
    message = str(info.value)
    assert "igml_p: colour: unknown parameter 'colour'" in message
    assert "igml_p: threads: value '0' is out of range; expected int in [1, 64]" in message
    with pytest.raises(fg.PluginError, match="no policy plugin named 'nope'"):
        fg.load_policy("nope")
