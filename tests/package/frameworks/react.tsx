// React 19 (and Next.js): <poisson-tree> typed through React.JSX, no declarations of the user's.
import 'poisson-tree/element';
import type { PoissonTreeElement } from 'poisson-tree/element';
import { useEffect, useRef, useState } from 'react';

export function Hero() {
  const ref = useRef<PoissonTreeElement>(null);
  const [full, setFull] = useState(0);
  useEffect(() => {
    const el = ref.current;
    if (!el) return;
    const saturated = (e: Event) => setFull((n) => n + 1 + 0 * e.timeStamp);
    el.addEventListener('saturated', saturated);
    return () => el.removeEventListener('saturated', saturated);
  }, []);
  return (
    <>
      <poisson-tree ref={ref} radius={8} loop seed={3} className="hero" data-x="1" aria-label="a tree" />
      <poisson-tree radius="12" scheme="dense" palette="red blue" line-width={2} onsaturated={(e) => e.type} />
      <output>{full}</output>
    </>
  );
}
// @ts-expect-error a misspelt attribute is a type error
export const misspelt = <poisson-tree radus={8} />;
// The figures: a ref to each one's class, <pt-stipple src>; nothing else of their own.
import type { BridsonSteps } from 'poisson-tree/explain';
export const figures = (r: { current: BridsonSteps | null }) => <><pt-bridson-steps ref={r} className="f" /><pt-stipple src="a.png" /><pt-voronoi /></>;
// @ts-expect-error a figure takes no radius
export const figure = <pt-voronoi radius={3} />;
// @ts-expect-error React's habit, onSaturated, would listen for "Saturated": refused
export const camel = <poisson-tree onSaturated={() => 0} />;
// @ts-expect-error scheme is "classic" or "dense"
export const scheme = <poisson-tree scheme="fast" />;
// @ts-expect-error a ref to another element type
export const wrongRef = (r: { current: HTMLCanvasElement | null }) => <poisson-tree ref={r} />;
