// Owns the scene panel: the scenes stored on the server (open one in a new session), and
// uploading one by dropping its files on the page or choosing them (a .glb, or a .gltf with its
// buffers and images), with a progress bar; an upload cut off resumes when the same files are
// given again. Opening or uploading starts a session and moves the page to it.
import { errorText, type Api } from '../api/client';
import { uploadScene } from '../api/sceneUpload';
import { withPrefix } from '../format';
import { h, panel } from './dom';

export class ScenePanel {
  readonly element: HTMLElement;
  private scenes = h('select', { 'data-testid': 'scene-list' });
  private bar = h('progress', { max: 1, value: 0, hidden: true, 'data-testid': 'upload-progress' });
  private status = h('div', { class: 'muted', 'data-testid': 'upload-status' });
  private input = h('input', { type: 'file', multiple: true, accept: '.glb,.gltf,.bin,.png,.jpg,.jpeg,.ktx2,.webp',
                               'data-testid': 'upload-input', hidden: true,
                               onchange: () => void this.upload([...(this.input.files ?? [])]) });

  constructor(private api: Api, currentScene: string, private open: (sceneId: string) => Promise<void>,
              dropTarget: HTMLElement) {
    this.element = panel('Scene',
      h('div', { class: 'row' }, this.scenes,
        h('button', { 'data-testid': 'open-scene', onclick: () => void this.open(this.scenes.value) }, 'open')),
      h('div', { class: 'row' }, this.input,
        h('button', { 'data-testid': 'upload-scene', onclick: () => this.input.click(),
                      title: 'or drop the files on the page' }, 'upload…'),
        h('span', { class: 'muted' }, 'or drop a .glb / .gltf here')),
      this.bar, this.status);
    dropTarget.addEventListener('dragover', (e) => { e.preventDefault(); dropTarget.classList.add('dropping'); });
    dropTarget.addEventListener('dragleave', () => dropTarget.classList.remove('dropping'));
    dropTarget.addEventListener('drop', (e) => {
      e.preventDefault();
      dropTarget.classList.remove('dropping');
      void this.upload([...(e.dataTransfer?.files ?? [])]);
    });
    void this.list(currentScene);
  }

  private async list(current: string): Promise<void> {
    try {
      const { scenes } = await this.api.scenes.listScenes({});
      this.scenes.replaceChildren(...scenes.map((s) => h('option', { value: s.sceneId },
        `${s.name} (${withPrefix(Number(s.triangles), 'triangles')})`)));
      this.scenes.value = current;
    } catch (e) {
      this.status.textContent = errorText('ListScenes', e);
    }
  }

  private async upload(files: File[]): Promise<void> {
    if (!files.some((f) => /\.(glb|gltf)$/i.test(f.name))) {
      this.status.textContent = 'give a .glb, or a .gltf with its buffers and images';
      return;
    }
    // The scene file first: the server takes the first .glb/.gltf as the scene.
    files.sort((a, b) => Number(/\.(glb|gltf)$/i.test(b.name)) - Number(/\.(glb|gltf)$/i.test(a.name)));
    this.bar.hidden = false;
    try {
      const scene = await uploadScene(this.api, files, sessionStorage, (sent, total) => {
        this.bar.value = total ? sent / total : 1;
        this.status.textContent = `uploading ${files[0].name}: ${withPrefix(sent, 'B')} of ${withPrefix(total, 'B')}`;
      });
      this.status.textContent = `stored ${scene.name}${scene.warnings.length ? ` (${scene.warnings.join('; ')})` : ''}`;
      await this.open(scene.sceneId);
    } catch (e) {
      this.status.textContent = `${errorText('upload', e)}; give the same files again to resume`;
    } finally {
      this.bar.hidden = true;
    }
  }
}
