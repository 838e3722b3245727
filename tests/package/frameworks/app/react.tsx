// docs/frameworks.md, React: a ref, an effect and addEventListener (reliable in Next.js too), and
// the typed `onsaturated` prop (React 19 on the client).
import './style.css';
import 'poisson-tree/element';
import type { PoissonTreeElement } from 'poisson-tree/element';
import { useEffect, useRef, useState } from 'react';
import { createRoot } from 'react-dom/client';

function Hero() {
  const ref = useRef<PoissonTreeElement>(null);
  const [full, setFull] = useState(0);
  const [prop, setProp] = useState(0);
  useEffect(() => {
    const el = ref.current!;
    const saturated = () => setFull((n) => n + 1);
    el.addEventListener('saturated', saturated);
    return () => el.removeEventListener('saturated', saturated);
  }, []);
  return (
    <>
      <poisson-tree ref={ref} radius={20} speed={100000} seed={3} loop />
      <poisson-tree radius={20} speed={100000} seed={4} onsaturated={() => setProp((n) => n + 1)} />
      <output id="ref">{full}</output>
      <output id="prop">{prop}</output>
    </>
  );
}
createRoot(document.getElementById('app')!).render(<Hero />);
