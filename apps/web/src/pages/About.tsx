// The About page (the paper's survey, S7): the background a student needs for the study component: what a
// volume is, how direct volume rendering and isosurface rendering work (with the paper's equations), how they
// compare, what each control does, and where the tool and its data come from.
import { CAMERA_KEYS } from "@volumevisual/renderer/core";
import { Link } from "../router/router.tsx";
import { PIPELINE_STEPS } from "../study/state/pipeline.ts";
import "./pages.css";

function Pipeline({ steps }: { steps: readonly { label: string }[] }) {
  return (
    <p className="vv-about-pipeline" aria-label={steps.map((s) => s.label).join(", then ")}>
      {steps.map((s, i) => (
        <span key={s.label}>
          <span className="vv-about-pipeline__step">{s.label}</span>
          {i < steps.length - 1 && <span aria-hidden="true"> → </span>}
        </span>
      ))}
    </p>
  );
}

export default function About() {
  return (
    <main id="main" className="vv-page vv-prose">
      <h1>About VolumeVisual</h1>
      <p>
        VolumeVisual is a web tool for learning <strong>volume visualization</strong>: showing a three-dimensional grid
        of measured or simulated values (a CT scan, a simulated flame) so that people can see its structure. It puts the
        two most used techniques side by side on the same data, so that you can compare them as you change them. It
        follows the design and evaluation published as{" "}
        <em>
          VolumeVisual: Design and Evaluation of an Educational Software Tool for Teaching and Learning Volume
          Visualization
        </em>
        , and adds two things the paper lists as future work: a superimposed view and a visible pipeline.
      </p>
      <p>
        <Link className="vv-button vv-button--primary" href="/study">
          Open the study component
        </Link>
      </p>

      <h2>Volumes</h2>
      <p>
        A volume is a scalar field sampled on a regular grid: one number per <em>voxel</em>, for example X-ray density
        in a CT scan, a signal strength in an MRI scan, or a temperature in a simulation. Between voxels, values are
        interpolated (trilinearly: from the eight voxels around a point). Scanned data sets often have voxels that are
        farther apart in one direction (thicker slices); VolumeVisual keeps the true proportions.
      </p>

      <h2>Direct volume rendering (left panel)</h2>
      <Pipeline steps={PIPELINE_STEPS.dvr} />
      <p>
        Direct volume rendering (DVR) makes an image from the whole volume without extracting any geometry. For every
        pixel a <strong>ray</strong> is cast from the eye through the volume (GPU raycasting). Along the ray the volume
        is <strong>sampled</strong> at regular steps, half a voxel apart at sampling rate 1.
      </p>
      <h3>Transfer function</h3>
      <p>
        The transfer function turns each sampled value into a color and an opacity: it decides what you see. Values made
        transparent contribute nothing; a narrow opacity peak picks out one material; the histogram behind the editor
        shows how common each value is. The isosurface in the right panel takes the transfer function&apos;s color at
        its isovalue, so you can find the same value in both panels.
      </p>
      <h3>Compositing</h3>
      <p>
        The samples are blended <strong>front to back</strong>: each adds its color, weighted by its opacity and by how
        much light still gets through the samples in front of it. With the accumulated color <var>C</var> and opacity{" "}
        <var>A</var>:
      </p>
      <p className="vv-equation">
        C<sub>i</sub> = (1 − A<sub>i−1</sub>) · C<sub>i</sub> + C<sub>i−1</sub>, A<sub>i</sub> = (1 − A<sub>i−1</sub>) ·
        A<sub>i</sub> + A<sub>i−1</sub>
      </p>
      <p>
        Once the ray is (almost) opaque it stops early: nothing behind could be seen. Colors are multiplied by their
        opacity before blending.
      </p>
      <h3>Sampling rate and opacity correction</h3>
      <p>
        More samples per ray show finer detail and cost more time. So that the image does not get brighter or darker
        with the rate, each sample&apos;s opacity is corrected from the reference rate <var>s₀</var> to the rate{" "}
        <var>s</var>:
      </p>
      <p className="vv-equation">
        A = 1 − (1 − A<sub>0</sub>)<sup>s₀ / s</sup>
      </p>
      <h3>Lighting</h3>
      <p>
        With lighting on, each sample is shaded with the Blinn-Phong model, using the volume&apos;s gradient (central
        differences) as the surface normal and a light at the eye: <strong>ambient</strong> light everywhere,{" "}
        <strong>diffuse</strong> light on surfaces facing the light, <strong>specular</strong> highlights whose size the{" "}
        <strong>shininess</strong> sets, and <strong>contrast</strong> (wrap lighting), which lets light wrap around
        shapes and softens the shading. Only regions where the values change (a strong gradient) look like surfaces;
        flat regions keep their transfer-function color.
      </p>

      <h2>Isosurface rendering (right panel)</h2>
      <Pipeline steps={PIPELINE_STEPS.ir} />
      <p>
        An <strong>isosurface</strong> is the surface where the data equals one value, the <em>isovalue</em>: the 3D
        version of a contour line on a map. The <strong>marching cubes</strong> algorithm visits every cell of eight
        voxels, finds where the isovalue lies on its edges, and connects those points into triangles. The triangles are
        lit with the same Blinn-Phong model and drawn like any 3D model.
      </p>
      <p>
        Which isovalues are worth showing? VolumeVisual samples many isovalues, compares every pair of their surfaces
        (the <strong>isosurface similarity map</strong>: bright where two surfaces are alike), and picks a few{" "}
        <strong>representative isovalues</strong> that are as different from each other as possible. The Isovalue slider
        steps through them.
      </p>

      <h2>Comparing the two</h2>
      <table className="vv-table">
        <thead>
          <tr>
            <th scope="col" />
            <th scope="col">Direct volume rendering</th>
            <th scope="col">Isosurface rendering</th>
          </tr>
        </thead>
        <tbody>
          <tr>
            <th scope="row">Shows</th>
            <td>Every value the transfer function makes visible, at once, including fuzzy and translucent structure</td>
            <td>One surface of one value: a sharp, opaque boundary</td>
          </tr>
          <tr>
            <th scope="row">Controlled by</th>
            <td>The transfer function (color and opacity per value), the sampling rate</td>
            <td>The isovalue</td>
          </tr>
          <tr>
            <th scope="row">Cost</th>
            <td>Every frame samples the volume along every ray</td>
            <td>Extraction once per isovalue; drawing the triangles is then fast</td>
          </tr>
          <tr>
            <th scope="row">Good for</th>
            <td>Soft tissue, flames, clouds, anything without a clear boundary; seeing the inside</td>
            <td>Bone, organs, clear material boundaries; measuring shapes</td>
          </tr>
          <tr>
            <th scope="row">Misses</th>
            <td>Depth cues can be weak; a poor transfer function hides everything</td>
            <td>Everything that is not exactly at the isovalue</td>
          </tr>
        </tbody>
      </table>
      <p>
        The <strong>Superimposed</strong> view draws the isosurface inside the volume rendering: rays stop at the opaque
        surface, so you see which part of the volume lies in front of it.
      </p>

      <h2>Using the study component</h2>
      <ul>
        <li>
          <strong>Panels</strong>: both show the same view; rotating, panning or zooming either moves both. Cutting and
          lighting apply to both.
        </li>
        <li>
          <strong>Transfer function editor</strong> (under the left panel): click to add a point, drag to move it,
          double-click or Delete to remove it, arrow keys to nudge the selected one; Undo and Redo, and a log-scale
          histogram.
        </li>
        <li>
          <strong>Color picker</strong> (under the right panel): colors the selected point.
        </li>
        <li>
          <strong>Control panel</strong> (right): the data set, then Cutting Plane, Lighting Parameters, Viewing
          Parameters, Volume Rendering and Isosurface Rendering, the data set&apos;s description, and Reset All.
        </li>
        <li>
          <strong>Sharing</strong>: the address always holds the whole view; Copy link and send it, and it opens exactly
          what you saw. Save image downloads either panel as a PNG.
        </li>
      </ul>
      <h3>Mouse, touch and keyboard</h3>
      <table className="vv-table">
        <tbody>
          <tr>
            <th scope="row">Mouse</th>
            <td>Drag to rotate; right-drag, middle-drag or Shift+drag to pan; wheel to zoom at the pointer</td>
          </tr>
          <tr>
            <th scope="row">Touch and touchpad</th>
            <td>One finger rotates; pinch to zoom; two fingers pan</td>
          </tr>
          {CAMERA_KEYS.map((k) => (
            <tr key={k.keys}>
              <th scope="row">{k.keys}</th>
              <td>{k.does} (click or Tab to a panel first)</td>
            </tr>
          ))}
          <tr>
            <th scope="row">Ctrl+Z / Ctrl+Shift+Z</th>
            <td>Undo and redo transfer function edits</td>
          </tr>
        </tbody>
      </table>

      <h2>Data and credits</h2>
      <p>
        The data sets are real scans and simulations from public collections, each credited in the control panel under
        its description, with its license and source. Where the paper&apos;s own data was not available, a data set of
        the same kind stands in for it and says so. The help tour is under <em>Help</em> in the control panel.
      </p>
    </main>
  );
}
